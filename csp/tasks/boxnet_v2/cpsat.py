"""Fewest-step BoxNet-v2 schedules: a greedy plan checked against the distance bound, else a
time-expanded CP-SAT model solved for T = bound, bound + 1, ... until feasible.

Boxes may share cells; the only coupling is that one arm per cell moves at most one box out per
step. Each box needs at least its Manhattan distance in steps, so the largest distance bounds
the makespan; a plan meeting it is optimal. Otherwise CP-SAT proves each shorter horizon
infeasible before the first feasible one is taken, which proves that horizon optimal.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from ortools.sat.python import cp_model

Cell = tuple[int, int]


@dataclass(frozen=True)
class SlideProblem:
    """Grid size and per box (same index) its start and goal cells, 0-based (row, col)."""

    rows: int
    cols: int
    starts: tuple[Cell, ...]
    goals: tuple[Cell, ...]

    def neighbours(self, cell: Cell) -> list[Cell]:
        r, c = cell
        cand = ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1))
        return [(a, b) for a, b in cand if 0 <= a < self.rows and 0 <= b < self.cols]


@dataclass
class ScheduleResult:
    """Positions of every box at times 0..T, the horizon's lower bound and how it was proved."""

    positions: list[tuple[Cell, ...]]
    lower_bound: int
    proven: bool
    bound_method: str
    solver: str


def manhattan(a: Cell, b: Cell) -> int:
    return abs(a[0] - b[0]) + abs(a[1] - b[1])


def distance_bound(problem: SlideProblem) -> int:
    return max((manhattan(s, g) for s, g in zip(problem.starts, problem.goals, strict=True)), default=0)


def greedy(problem: SlideProblem, limit: int = 1000) -> list[tuple[Cell, ...]]:
    """Each step, every cell's arm moves out the unfinished box there that is farthest from its goal."""
    state = list(problem.starts)
    positions = [tuple(state)]
    while any(s != g for s, g in zip(state, problem.goals, strict=True)) and len(positions) <= limit:
        chosen: dict[Cell, int] = {}
        for k, cell in enumerate(state):
            if cell == problem.goals[k]:
                continue
            best = chosen.get(cell)
            if best is None or manhattan(cell, problem.goals[k]) > manhattan(cell, problem.goals[best]):
                chosen[cell] = k
        for cell, k in chosen.items():
            g = problem.goals[k]
            step = (1 if g[0] > cell[0] else -1, 0) if g[0] != cell[0] else (0, 1 if g[1] > cell[1] else -1)
            state[k] = (cell[0] + step[0], cell[1] + step[1])
        positions.append(tuple(state))
    return positions


def cpsat_horizon(problem: SlideProblem, horizon: int, seconds: float) -> tuple[str, list[tuple[Cell, ...]] | None]:
    """Solve the time-expanded model for `horizon` steps: ('feasible', plan), ('infeasible', None) or ('unknown', None)."""
    model = cp_model.CpModel()
    cells = [(r, c) for r in range(problem.rows) for c in range(problem.cols)]
    at: dict[tuple[int, int, Cell], cp_model.IntVar] = {}
    for k, (s, g) in enumerate(zip(problem.starts, problem.goals, strict=True)):
        for t in range(horizon + 1):
            # Only cells reachable from the start by t and leaving time to reach the goal.
            live = [c for c in cells if manhattan(s, c) <= t and manhattan(c, g) <= horizon - t]
            if not live:
                return "infeasible", None
            for c in live:
                at[k, t, c] = model.new_bool_var(f"at_{k}_{t}_{c[0]}_{c[1]}")
            model.add_exactly_one(at[k, t, c] for c in live)
    leaving: dict[tuple[int, Cell], list[cp_model.IntVar]] = {}
    for (k, t, c), var in at.items():
        if t == horizon:
            continue
        stay = at.get((k, t + 1, c))
        # A box in c at t is in c or a neighbour at t + 1.
        nxt = [at[k, t + 1, d] for d in [c, *problem.neighbours(c)] if (k, t + 1, d) in at]
        model.add_bool_or([*nxt, var.Not()])
        moved = model.new_bool_var(f"leave_{k}_{t}_{c[0]}_{c[1]}")
        if stay is None:
            model.add(moved >= var)
        else:
            model.add(moved >= var - stay)
        leaving.setdefault((t, c), []).append(moved)
    for movers in leaving.values():
        if len(movers) > 1:
            model.add_at_most_one(movers)
    solver = cp_model.CpSolver()
    solver.parameters.num_workers = 1
    solver.parameters.max_time_in_seconds = max(seconds, 0.01)
    status = solver.solve(model)
    if status == cp_model.INFEASIBLE:
        return "infeasible", None
    if status not in (cp_model.FEASIBLE, cp_model.OPTIMAL):
        return "unknown", None
    positions = []
    for t in range(horizon + 1):
        positions.append(tuple(
            next(c for c in cells if (k, t, c) in at and solver.boolean_value(at[k, t, c]))
            for k in range(len(problem.starts))
        ))
    return "feasible", positions


def solve_slide(problem: SlideProblem, budget_s: float | None = None) -> ScheduleResult:
    """Fewest steps, proven by the distance bound or by CP-SAT infeasibility of every shorter horizon."""
    deadline = time.perf_counter() + (budget_s if budget_s is not None else 3600.0)
    bound = distance_bound(problem)
    plan = greedy(problem)
    if len(plan) - 1 == bound:
        return ScheduleResult(plan, bound, True, "max over boxes of Manhattan distance, met by a greedy plan",
                              "greedy+bound")
    horizon = bound
    while horizon < len(plan) - 1:
        status, found = cpsat_horizon(problem, horizon, deadline - time.perf_counter())
        if status == "feasible":
            assert found is not None
            return ScheduleResult(found, horizon, True,
                                  f"CP-SAT time-expanded model infeasible for every horizon from the distance bound "
                                  f"{bound} to {horizon - 1} steps" if horizon > bound else
                                  "max over boxes of Manhattan distance, met by CP-SAT", "cpsat")
        if status == "unknown":
            return ScheduleResult(plan, horizon, False, f"CP-SAT proved horizons below {horizon} infeasible; "
                                  "stopped at the time budget", "greedy")
        horizon += 1
    return ScheduleResult(plan, horizon, True, f"CP-SAT time-expanded model infeasible for every horizon from the "
                          f"distance bound {bound} to {horizon - 1} steps; greedy plan meets it", "greedy+cpsat")
