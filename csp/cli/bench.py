"""`python -m csp.bench TOPIC [ARGS]`: run a benchmark: a module of `csp.bench` or a family's declared one."""

from __future__ import annotations

import importlib
import pkgutil
import sys
from collections.abc import Callable
from typing import cast

import csp.bench as package
from csp.tasks.offers import Bench


def _module(name: str) -> Callable[[], Bench]:
    """A loader of the benchmark module `name` (imported only when its topic runs)."""
    return lambda: cast(Bench, importlib.import_module(name))


def topic_modules() -> dict[str, Callable[[], Bench]]:
    """Topic name -> its benchmark's loader: the shared ones of csp.bench (the motion planners' too), each family's declared one."""
    from csp.tasks.base import get_task, task_names

    found = {m.name: _module(f"csp.bench.{m.name}") for m in pkgutil.iter_modules(package.__path__)
             if not m.name.startswith("_")}
    found.update({name: load for name in task_names() if (load := get_task(name).offers.bench) is not None})
    return found


def topics() -> list[str]:
    return sorted(topic_modules())


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in {"-h", "--help"} or argv[0] not in topics():
        print(f"usage: python -m csp.bench {{{','.join(topics())}}} [ARGS]", file=sys.stderr)
        return 0 if argv and argv[0] in {"-h", "--help"} else 2
    return int(topic_modules()[argv[0]]().main(argv[1:]) or 0)


if __name__ == "__main__":
    raise SystemExit(main())
