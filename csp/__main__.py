"""`python -m csp +task=<task> ...`: the run command line (csp.cli.run); `python -m csp score ...` (csp.cli.score)."""

import sys

from csp.cli.run import exit_process, main

if __name__ == "__main__":
    if sys.argv[1:2] == ["score"]:  # answers recorded elsewhere, judged here: no Hydra job
        from csp.cli.score import main as score

        raise SystemExit(score(sys.argv[2:]))
    exit_process(main())
