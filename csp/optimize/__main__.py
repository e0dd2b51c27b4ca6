"""`python -m csp.optimize +task=<task> ...`: the prompt-optimisation command line (the job is csp.optimize.cli.run)."""

import sys

from csp.cli.run import hydra_command
from csp.optimize.cli import run

if __name__ == "__main__":
    raise SystemExit(hydra_command(run, "optimize", sys.argv[1:]))
