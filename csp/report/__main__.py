"""`python -m csp.report PATH...`: the report command line (csp.cli.report)."""

from csp.cli.report import main

if __name__ == "__main__":
    raise SystemExit(main())
