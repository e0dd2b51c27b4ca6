"""Exact BoxLift: fewest steps, by CP-SAT feasibility checks for T = lower bound, lower bound + 1, ..."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from ortools.sat.python import cp_model

from csp.tasks.boxlift.bounds import Aggregate, aggregate, group_cap, lower_bound
from csp.tasks.boxlift.colgen import config_bound, cover_with_columns, dive
from csp.tasks.boxlift.greedy import Step, first_fit_plan, greedy_plan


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
    """Fewest steps for the instance: heuristic upper bounds; counting and lifter-time LP bounds; a
    short CP-SAT check of the bound; the configuration LP bound with a cover by its columns and LP
    diving; then CP-SAT checks per T from the lower bound up until a plan is found or time runs out."""
    start = time.perf_counter()

    def left(share: float = 1.0) -> float | None:
        return None if budget_s is None else share * (budget_s - (time.perf_counter() - start))

    agg = aggregate(boxes, lifters)
    greedy = greedy_plan(boxes, lifters)
    state = _Search(best=min((greedy, first_fit_plan(boxes, lifters)), key=len), status=[])
    state.lb, state.method = lower_bound(agg)
    # Most gaps close at once in CP-SAT (a plan of lb steps found); give that a short first try.
    if budget_s is not None:
        state.check_up(agg, workers, lambda: left(0.15))
    if state.lb < len(state.best):
        # The configuration LP is the strong bound; its columns often hold a plan of lb steps.
        cg = config_bound(boxes, lifters, state.best, budget_s=left(0.4), stop_at=len(state.best))
        if cg.bound > state.lb:
            state.lb = cg.bound
            state.method = "configuration LP" if cg.converged else "configuration LP (Farley)"
        state.status.append(f"config LP {cg.lp_value:.3f} after {cg.iterations} rounds")
        if state.lb < len(state.best):
            plan = cover_with_columns(cg.columns, boxes, lifters, state.lb, left(0.2))
            if plan is not None:
                state.improve(plan, "covered by LP columns")
        if state.lb < len(state.best):
            plan = dive(boxes, lifters, left(0.85))
            if plan is not None:
                state.improve(plan, "LP diving")
    state.check_up(agg, workers, left)
    return BoxLiftResult(
        plan=state.best,
        steps=len(state.best),
        lower_bound=state.lb,
        bound_method=state.method,
        greedy_budget=len(greedy),
        seconds=time.perf_counter() - start,
        status=state.status,
    )


@dataclass
class _Search:
    """The best plan and the best bound so far, with a log of what moved them."""

    best: list[Step]
    status: list[str]
    lb: int = 0
    method: str = ""

    def improve(self, plan: list[Step], how: str) -> None:
        if len(plan) < len(self.best):
            self.best = plan
            self.status.append(f"{how}: {len(plan)} steps")

    def check_up(self, agg: Aggregate, workers: int, time_left: Callable[[], float | None]) -> None:
        """CP-SAT feasibility for T = lb, lb + 1, ... until a plan is found or time runs out."""
        while self.lb < len(self.best):
            rest = time_left()
            if rest is not None and rest <= 0.01:
                return
            verdict, plan = feasible_in(agg, self.lb, rest, workers)
            self.status.append(f"T={self.lb}: {verdict}")
            if verdict == "feasible" and plan is not None:
                self.improve(plan, "cp-sat")
                return
            if verdict != "infeasible":
                return
            self.lb, self.method = self.lb + 1, "cp-sat infeasibility of fewer steps"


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
