"""`python -m csp.recorded report DIR [--here RUNS...] [-o OUT]` and `agreement DIR`: reports of recorded runs."""

from csp.recorded.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
