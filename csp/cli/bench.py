"""`python -m csp.bench TOPIC [ARGS]`: run a benchmark: a module of `csp.bench`, `motion`, or a family's `bench` module."""

from __future__ import annotations

import importlib
import importlib.util
import pkgutil
import sys

import csp.bench as package


def topic_modules() -> dict[str, str]:
    """Topic name -> module: the shared benchmarks of csp.bench, the motion planners, each family's own."""
    import csp.tasks as tasks

    found = {m.name: f"csp.bench.{m.name}" for m in pkgutil.iter_modules(package.__path__) if not m.name.startswith("_")}
    found["motion"] = "csp.motion.bench"
    for info in pkgutil.iter_modules(tasks.__path__):
        if info.ispkg and importlib.util.find_spec(f"csp.tasks.{info.name}.bench") is not None:
            found[info.name] = f"csp.tasks.{info.name}.bench"
    return found


def topics() -> list[str]:
    return sorted(topic_modules())


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in {"-h", "--help"} or argv[0] not in topics():
        print(f"usage: python -m csp.bench {{{','.join(topics())}}} [ARGS]", file=sys.stderr)
        return 0 if argv and argv[0] in {"-h", "--help"} else 2
    module = importlib.import_module(topic_modules()[argv[0]])
    return int(module.main(argv[1:]) or 0)


if __name__ == "__main__":
    raise SystemExit(main())
