"""`python -m csp.bench TOPIC [ARGS]`: the benchmark command line (csp.cli.bench)."""

from csp.cli.bench import main

if __name__ == "__main__":
    raise SystemExit(main())
