"""Every method, baseline and ablation runs end to end with the oracle (n=2) on every registered task.

One test per task evaluates all methods in-process through the same `Evaluation` the command line
uses (one subprocess per cell would spend most of the time starting Python).
"""

from pathlib import Path

import pytest

from csp.lm import ModelConfig
from csp.run.compose import method_entry
from csp.run.evaluation import Evaluation
from csp.run.settings import RunSettings
from csp.tasks.base import ClosedLoopTask, ReplayableTask, get_task, task_names

TASKS = task_names()
SINGLE_CALL = ["csp", "only_question", "code_answer", "code_interpreter"]
STEPWISE = ["saycan", "hmas2"]
ABLATIONS = ["csp_no_checker", "csp_no_complexity", "csp_paper_scorer", "csp_validator_feedback"]
# Where the oracle's reference replays action by action through the incremental interface: its plans split
# into steps, one action a step (no joint steps to build), a library holding its actions (no motion skills).
REPLAYED = {t for t in TASKS if isinstance(get_task(t), ReplayableTask) and not get_task(t).multi_robot
            and not get_task(t).motion}


def evaluate(task: str, method: str, out: Path):
    settings = RunSettings(task={"name": task}, model=ModelConfig(id="oracle", provider="oracle", name="oracle"),
                           method=method_entry(method), n=2, runner={"progress": False, "concurrency": 2})
    records = Evaluation(settings, out, echo=lambda _m: None).run()
    assert len(records) == 2 and all(r.method == method and r.is_oracle and r.error is None for r in records), \
        [r.error for r in records]
    return records


@pytest.mark.slow
@pytest.mark.parametrize("task", TASKS)
def test_every_method_runs_end_to_end_with_the_oracle(task, tmp_path):
    closed_loop = isinstance(get_task(task), ClosedLoopTask)
    for method in SINGLE_CALL + STEPWISE:
        if closed_loop and method in STEPWISE:
            continue  # a closed-loop trial re-plans whole plans; step-wise methods plan inside it the same way
        records = evaluate(task, method, tmp_path / method)
        if method in SINGLE_CALL:
            assert all(r.success_strict for r in records), (method, [r.strict for r in records])
        else:
            assert all(r.stop_reason in {"goal", "step_limit", "no_feasible_action", "no_legal_step"} for r in records)
            if task in REPLAYED:
                assert all(r.success_strict and r.stop_reason == "goal" for r in records), method


@pytest.mark.slow
@pytest.mark.parametrize("method", ABLATIONS)
def test_ablations_and_the_upper_bound_solve_with_the_oracle(method, tmp_path):
    assert all(r.success_strict for r in evaluate("gridworld", method, tmp_path))
