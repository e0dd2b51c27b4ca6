"""Exact BoxLift: fewest steps, by CP-SAT feasibility checks for T = lower bound, lower bound + 1, ..."""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

from ortools.sat.python import cp_model

from csp.solvers.boxlift_bounds import Aggregate, aggregate, group_cap, lower_bound
from csp.solvers.boxlift_colgen import config_bound, cover_with_columns, dive
from csp.solvers.boxlift_greedy import Step, first_fit_plan, greedy_plan


@dataclass
class BoxLiftResult:
    """The best plan found, its step count, a proven lower bound and how it was obtained."""

    plan: list[Step]
    steps: int
    lower_bound: int
    bound_method: str
    greedy_budget: int
    seconds: float
    status: list[str] = field(default_factory=list)  # one "T=..: feasible/infeasible/unknown" per check

    @property
    def proven(self) -> bool:
        return self.steps == self.lower_bound


def solve_boxlift(
    boxes: Sequence[int], lifters: Sequence[int], budget_s: float | None = 10.0, workers: int = 1
) -> BoxLiftResult:
    """Fewest steps for the instance: heuristic upper bounds; counting, lifter-time LP and configuration
    LP lower bounds; a cover by the LP's columns; then one CP-SAT satisfiability check per T from the
    lower bound up until a plan is found or time runs out."""
    start = time.perf_counter()

    def left() -> float | None:
        return None if budget_s is None else budget_s - (time.perf_counter() - start)

    greedy = greedy_plan(boxes, lifters)
    best = min((greedy, first_fit_plan(boxes, lifters)), key=len)
    lb, method = lower_bound(aggregate(boxes, lifters))
    status: list[str] = []
    if lb < len(best):
        # The configuration LP is the strong bound; its columns often hold a plan of lb steps.
        share = None if budget_s is None else 0.4 * budget_s
        cg = config_bound(boxes, lifters, best, budget_s=share, stop_at=len(best))
        if cg.bound > lb:
            lb, method = cg.bound, "configuration LP" if cg.converged else "configuration LP (Farley)"
        status.append(f"config LP {cg.lp_value:.3f} after {cg.iterations} rounds")
        if lb < len(best):
            rest = left()
            plan = cover_with_columns(cg.columns, boxes, lifters, lb, None if rest is None else 0.3 * rest)
            if plan is not None:
                best = plan
                status.append(f"T={lb}: covered by LP columns")
        if lb < len(best):
            rest = left()
            plan = dive(boxes, lifters, None if rest is None else 0.5 * rest)
            if plan is not None and len(plan) < len(best):
                best = plan
                status.append(f"LP diving: {len(plan)} steps")
    agg = aggregate(boxes, lifters)
    t = lb
    while t < len(best):
        rest = left()
        if rest is not None and rest <= 0.01:
            break
        verdict, plan = feasible_in(agg, t, rest, workers)
        status.append(f"T={t}: {verdict}")
        if verdict == "feasible" and plan is not None:
            best = plan
            break
        if verdict != "infeasible":
            break
        lb, method = t + 1, "cp-sat infeasibility of fewer steps"
        t += 1
    return BoxLiftResult(
        plan=best,
        steps=len(best),
        lower_bound=lb,
        bound_method=method,
        greedy_budget=len(greedy),
        seconds=time.perf_counter() - start,
        status=status,
    )


def feasible_in(agg: Aggregate, steps: int, budget_s: float | None, workers: int) -> tuple[str, list[Step] | None]:
    """Can every box be lifted in `steps` steps? Integer counts per (box type, lifter group, step)
    keep identical boxes and identical lifters free of symmetry; steps are sorted by lifted weight."""
    model = cp_model.CpModel()
    x: dict[tuple[int, int, int], cp_model.IntVar] = {}
    for i, gs in enumerate(agg.groups):
        for j in range(len(gs)):
            for t in range(steps):
                x[i, j, t] = model.new_int_var(0, agg.box_counts[i], f"x{i}_{j}_{t}")
    for i, gs in enumerate(agg.groups):
        model.add(sum(x[i, j, t] for j in range(len(gs)) for t in range(steps)) == agg.box_counts[i])
    for t in range(steps):
        for k, n in enumerate(agg.lifter_counts):
            model.add(sum(g[k] * x[i, j, t] for i, gs in enumerate(agg.groups) for j, g in enumerate(gs) if g[k]) <= n)
        # Implied by the per-type limits, but it gives the LP a capacity cut per step.
        model.add(
            sum(group_cap(agg, g) * x[i, j, t] for i, gs in enumerate(agg.groups) for j, g in enumerate(gs))
            <= agg.total_cap
        )
    loads = [
        sum(agg.weights[i] * x[i, j, t] for i, gs in enumerate(agg.groups) for j in range(len(gs)))
        for t in range(steps)
    ]
    for t in range(steps - 1):
        model.add(loads[t] >= loads[t + 1])
    solver = cp_model.CpSolver()
    solver.parameters.num_workers = workers
    if budget_s is not None:
        solver.parameters.max_time_in_seconds = max(0.01, budget_s)
    code = solver.solve(model)
    if code == cp_model.INFEASIBLE:
        return "infeasible", None
    if code not in (cp_model.FEASIBLE, cp_model.OPTIMAL):
        return "unknown", None
    return "feasible", _decode(agg, steps, {key: solver.value(v) for key, v in x.items()})


def _decode(agg: Aggregate, steps: int, counts: dict[tuple[int, int, int], int]) -> list[Step]:
    """Concrete lifter indices from type counts: the lifters of a type, in list order, share out."""
    plan: list[Step] = []
    for t in range(steps):
        pools = [list(idx) for idx in agg.lifter_indices]
        step: Step = []
        for i, gs in enumerate(agg.groups):
            for j, g in enumerate(gs):
                for _ in range(counts[i, j, t]):
                    chosen = [pools[k].pop(0) for k, m in enumerate(g) for _ in range(m)]
                    step.append((agg.weights[i], sorted(chosen)))
        plan.append(step)
    return [s for s in plan if s]
