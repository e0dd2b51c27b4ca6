"""`python -m csp.tasks`: the task command line (see csp.tasks.cli)."""

from csp.tasks.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
