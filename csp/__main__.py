"""`python -m csp +task=<task> ...`: the run command line (csp.cli.run)."""

from csp.cli.run import main

if __name__ == "__main__":
    raise SystemExit(main())
