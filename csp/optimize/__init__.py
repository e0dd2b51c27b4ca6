"""`python -m csp.optimize +task=... model=... optimizer=bootstrap|mipro|gepa`: compile a method's DSPy
program against the task's validator on the `train` split, measure it on `dev` before and after,
and save the compiled program (DSPy JSON) with its provenance, a before/after table and every call
priced per role and phase in the run folder. `optimize.max_cost_usd` caps the spend, a provider fault
stops it in one line keeping what was done, and the same folder resumes.

Load the result in any later run or sweep with `method.program=PATH/program.json`.

Modules: settings (the config), program (examples, metrics, the rollout wrapper), optimizers (DSPy's
optimisers wired up), accounting (the ledger), budget and halt (the cap and the stop), estimate,
scoreboard (the best program so far), checkpoint (the folder's attempts), gepa_stop, report, job (one
optimisation), testsplit and compare (optimisers compared on the test split), cli (the Hydra job).
"""

from csp.optimize.cli import run
from csp.optimize.program import OnInstance, examples, feedback_metric, success_metric
from csp.optimize.settings import OPTIMIZERS, OptimizerConfig

__all__ = ["OPTIMIZERS", "OnInstance", "OptimizerConfig", "examples", "feedback_metric", "run", "success_metric"]
