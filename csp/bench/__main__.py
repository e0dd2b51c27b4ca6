"""`python -m csp.bench TOPIC [ARGS]`: run the benchmark module `csp.bench.TOPIC`."""

from __future__ import annotations

import importlib
import pkgutil
import sys

import csp.bench as package


def topics() -> list[str]:
    return sorted(m.name for m in pkgutil.iter_modules(package.__path__) if not m.name.startswith("_"))


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in {"-h", "--help"} or argv[0] not in topics():
        print(f"usage: python -m csp.bench {{{','.join(topics())}}} [ARGS]", file=sys.stderr)
        return 0 if argv and argv[0] in {"-h", "--help"} else 2
    module = importlib.import_module(f"csp.bench.{argv[0]}")
    return int(module.main(argv[1:]) or 0)


if __name__ == "__main__":
    raise SystemExit(main())
