"""A thin layer over OR-Tools CP-SAT: assignment, scheduling and bin packing, each with a time limit.

Costs, durations and sizes must be integers (CP-SAT is an integer solver): scale real numbers first.
Every function returns a result whose `status` is "optimal", "feasible" (time limit hit with a
solution), "infeasible" or "unknown" (time limit hit with none).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # at run time each function imports it: a program that never solves never loads OR-Tools
    from ortools.sat.python import cp_model


@dataclass(frozen=True)
class Assignment:
    """Task j -> agent `agent_of[j]`; `cost` is the objective; `status` as in the module docstring."""

    status: str
    agent_of: list[int] = field(default_factory=list)
    cost: int | None = None


@dataclass(frozen=True)
class Schedule:
    """Start time of each job, the makespan and the solver status."""

    status: str
    starts: list[int] = field(default_factory=list)
    makespan: int | None = None


@dataclass(frozen=True)
class Packing:
    """Bin of each item, the number of bins used and the solver status."""

    status: str
    bin_of: list[int] = field(default_factory=list)
    bins: int | None = None


def solve(model: cp_model.CpModel, time_limit_s: float = 10.0, workers: int = 1) -> tuple[str, cp_model.CpSolver]:
    """Solve a `cp_model.CpModel` within `time_limit_s`; returns (status name, solver)."""
    from ortools.sat.python import cp_model

    solver = cp_model.CpSolver()
    solver.parameters.max_time_in_seconds = float(time_limit_s)
    # One worker by default: deterministic, and fair to a sandbox with a CPU-time limit.
    solver.parameters.num_workers = int(workers)
    code = solver.solve(model)
    names = {cp_model.OPTIMAL: "optimal", cp_model.FEASIBLE: "feasible", cp_model.INFEASIBLE: "infeasible"}
    return names.get(code, "unknown"), solver


def assign(costs: Sequence[Sequence[int | None]], *, capacity: int | Sequence[int] = 1,
           time_limit_s: float = 10.0) -> Assignment:
    """Give every task (column) to one agent (row) at least total cost; None forbids a pair; agent i takes <= capacity[i] tasks."""
    from ortools.sat.python import cp_model

    agents, tasks = len(costs), len(costs[0]) if costs else 0
    caps = [capacity] * agents if isinstance(capacity, int) else list(capacity)
    model = cp_model.CpModel()
    allowed = {(i, j): int(c) for i in range(agents) for j, c in enumerate(costs[i]) if c is not None}
    x = {pair: model.new_bool_var(f"x{pair[0]}_{pair[1]}") for pair in allowed}
    for j in range(tasks):
        model.add_exactly_one([x[i, j] for i in range(agents) if (i, j) in x])
    for i in range(agents):
        model.add(sum(x[i, j] for j in range(tasks) if (i, j) in x) <= caps[i])
    model.minimize(sum(allowed[pair] * var for pair, var in x.items()))
    status, solver = solve(model, time_limit_s)
    if status not in ("optimal", "feasible"):
        return Assignment(status)
    agent_of = [next(i for i in range(agents) if (i, j) in x and solver.value(x[i, j])) for j in range(tasks)]
    return Assignment(status, agent_of, int(round(solver.objective_value)))


def schedule(durations: Sequence[int], *, demands: Sequence[int] | None = None, capacity: int = 1,
             precedences: Sequence[tuple[int, int]] = (), horizon: int | None = None,
             time_limit_s: float = 10.0) -> Schedule:
    """Least-makespan schedule of jobs sharing one resource of `capacity` (job j uses demands[j]); (a, b) means b starts after a ends."""
    from ortools.sat.python import cp_model

    n = len(durations)
    need = list(demands) if demands is not None else [1] * n
    top = horizon if horizon is not None else int(sum(durations))
    model = cp_model.CpModel()
    starts = [model.new_int_var(0, top, f"s{j}") for j in range(n)]
    ends = [model.new_int_var(0, top, f"e{j}") for j in range(n)]
    intervals = [model.new_interval_var(starts[j], int(durations[j]), ends[j], f"i{j}") for j in range(n)]
    model.add_cumulative(intervals, need, capacity)
    for a, b in precedences:
        model.add(starts[b] >= ends[a])
    makespan = model.new_int_var(0, top, "makespan")
    if n:
        model.add_max_equality(makespan, ends)
    model.minimize(makespan)
    status, solver = solve(model, time_limit_s)
    if status not in ("optimal", "feasible"):
        return Schedule(status)
    return Schedule(status, [int(solver.value(s)) for s in starts], int(solver.value(makespan)))


def bin_packing(sizes: Sequence[int], capacity: int, *, max_bins: int | None = None,
                time_limit_s: float = 10.0) -> Packing:
    """Pack items of `sizes` into the fewest bins of `capacity` (at most `max_bins`)."""
    from ortools.sat.python import cp_model

    n = len(sizes)
    bins = max_bins if max_bins is not None else n
    model = cp_model.CpModel()
    x = {(i, b): model.new_bool_var(f"x{i}_{b}") for i in range(n) for b in range(bins)}
    used = [model.new_bool_var(f"u{b}") for b in range(bins)]
    for i in range(n):
        model.add_exactly_one([x[i, b] for b in range(bins)])
    for b in range(bins):
        model.add(sum(int(sizes[i]) * x[i, b] for i in range(n)) <= capacity * used[b])
        if b:
            model.add(used[b] <= used[b - 1])  # symmetry breaking: bins fill in order
    model.minimize(sum(used))
    status, solver = solve(model, time_limit_s)
    if status not in ("optimal", "feasible"):
        return Packing(status)
    bin_of = [next(b for b in range(bins) if solver.value(x[i, b])) for i in range(n)]
    return Packing(status, bin_of, int(sum(solver.value(u) for u in used)))
