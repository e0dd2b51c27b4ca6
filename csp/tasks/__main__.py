"""`python -m csp.tasks`: the task command line (see csp.cli.tasks)."""

from csp.cli.tasks import main

if __name__ == "__main__":
    raise SystemExit(main())
