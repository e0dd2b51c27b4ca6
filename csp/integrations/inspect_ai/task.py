"""csp's benchmark as an inspect task: `inspect eval csp/benchmark -T task=gridworld -T split=test -T n=20`."""

from __future__ import annotations

from typing import Any

from inspect_ai import Task, task
from inspect_ai.solver import Solver, generate

from csp import sandbox
from csp.integrations.inspect_ai.oracle_model import note_task
from csp.integrations.inspect_ai.samples import samples_of
from csp.integrations.inspect_ai.scorer import csp_scorer
from csp.integrations.inspect_ai.solver import csp_method_solver, method_config
from csp.run.labels import method_label
from csp.run.selection import select
from csp.tasks.base import get_task
from csp.tasks.store import benchmark_id, load_instances

# `-T method=generate`: inspect's own generate() on the bare question, judged by csp's validators.
PLAIN_GENERATE = "generate"


def _listed(value: Any, kind: type) -> list[Any] | None:
    """A -T value given as one item, a comma-separated text or a list."""
    if value is None or value == "":
        return None
    items = value.split(",") if isinstance(value, str) else value if isinstance(value, list) else [value]
    return [kind(str(item).strip()) for item in items]


@task
def benchmark(task: str = "gridworld", split: str = "test", n: int | None = None, tiers: Any = None,
              ids: Any = None, method: str = "csp", max_rounds: int | None = None) -> Task:
    """One csp task's split as an inspect task: its instances as samples, a csp method as solver, csp's validators
    as scorer. `method=generate` leaves the answer to inspect's generate() alone."""
    csp_task = get_task(task)
    stored = load_instances(task, split)
    chosen = select(stored, n=n, tiers=_listed(tiers, int), ids=_listed(ids, str))
    note_task(task, split)
    settings = {"max_rounds": max_rounds} if max_rounds is not None else {}
    solver: Solver
    if method == PLAIN_GENERATE:
        solver, label = generate(), PLAIN_GENERATE
    else:
        solver, label = csp_method_solver(method, **settings), method_label(method_config(method, settings))
    ident = benchmark_id(task, stored)
    return Task(dataset=samples_of(csp_task, chosen, split), solver=solver, scorer=csp_scorer(),
                name=f"csp/{task}", version=ident.version or 0,
                metadata={"csp_task": task, "split": split, "benchmark_version": ident.version,
                          "instances_hash": ident.instances_hash, "method_label": label,
                          "isolation": sandbox.isolation_label()})
