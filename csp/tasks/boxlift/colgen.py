"""The configuration LP for BoxLift by column generation: a lower bound and candidate steps.

A column is one feasible step (a set of boxes, each with its own disjoint lifter group). The LP
covers every box at least once with the fewest columns; its optimum rounded up bounds the number
of steps from below, and is far tighter than the lifter-time LP, as in bin packing."""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linprog
from scipy.sparse import csc_matrix


@dataclass
class ConfigBound:
    """The rounded-up LP bound (or the Farley bound if cut short) and the columns generated."""

    bound: int
    lp_value: float
    converged: bool
    columns: list[tuple[tuple[int, int], ...]]  # each a tuple of (box index, lifter mask)
    iterations: int
    usage: list[float]  # the last master LP's value of each column


def minimal_masks(weight: int, lifters: Sequence[int]) -> list[int]:
    """Lifter sets (bit masks) that carry `weight` and from which no lifter can be dropped."""
    n = len(lifters)
    caps = [sum(c for j, c in enumerate(lifters) if m >> j & 1) for m in range(1 << n)]
    return [
        m
        for m in range(1, 1 << n)
        if caps[m] >= weight and all(caps[m & ~(1 << j)] < weight for j in range(n) if m >> j & 1)
    ]


def price(duals: Sequence[float] | np.ndarray, masks: Sequence[Sequence[int]], n_lifters: int) -> tuple[float, tuple]:
    """The step of highest total dual value: a 0/1 knapsack over boxes with lifter sets as capacity."""
    full = (1 << n_lifters) - 1
    states = np.arange(full + 1)
    best = np.zeros(full + 1)  # best[m]: most value with the lifters of m
    layers: list[tuple[int, np.ndarray]] = []  # per useful box: the mask it took at each state, or -1
    for b, y in enumerate(duals):
        if y <= 1e-9:
            continue
        new = best.copy()
        took = np.full(full + 1, -1)
        for s in masks[b]:
            fits = (states & s) == s
            cand = np.where(fits, y + best[states ^ s], -np.inf)
            better = cand > new + 1e-12
            new = np.where(better, cand, new)
            took = np.where(better, s, took)
        best = new
        layers.append((b, took))
    # Walk back from the full lifter set: a box that took lifters at this state is in the step.
    column = []
    m = full
    for b, took in reversed(layers):
        if took[m] >= 0:
            column.append((b, int(took[m])))
            m ^= int(took[m])
    return float(best[full]), tuple(sorted(column))


def config_bound(
    boxes: Sequence[int],
    lifters: Sequence[int],
    seed_steps: Sequence[Sequence[tuple[int, Sequence[int]]]] = (),
    budget_s: float | None = 30.0,
    stop_at: int | None = None,
    seed_columns: Sequence[tuple] = (),
) -> ConfigBound:
    """Column generation until no step prices out, time runs out, or the bound reaches `stop_at`."""
    start = time.perf_counter()
    n = len(lifters)
    masks = [minimal_masks(w, lifters) for w in boxes]
    columns: dict[tuple, None] = {}
    for b, ms in enumerate(masks):
        columns[((b, min(ms, key=lambda m: bin(m).count("1"))),)] = None
    for step in seed_steps:
        columns[_column_of(step, boxes, lifters)] = None
    for col in seed_columns:
        columns[tuple(col)] = None
    farley = 0
    it = 0
    while True:
        it += 1
        cols = list(columns)
        value, duals, usage = _solve_master(cols, len(boxes))
        top, column = price(duals, masks, n)
        if top > 1e-12:
            farley = max(farley, math.ceil(value / top - 1e-6))
        converged = top <= 1 + 1e-7
        out_of_time = budget_s is not None and time.perf_counter() - start > budget_s
        reached = stop_at is not None and farley >= stop_at
        # A priced column already present means the LP duals are numerically off: keep the Farley bound.
        if converged or out_of_time or reached or column in columns:
            bound = math.ceil(value - 1e-6) if converged else farley
            return ConfigBound(max(bound, farley), value, converged, cols, it, usage)
        columns[column] = None


def _solve_master(cols: list[tuple], n_boxes: int) -> tuple[float, np.ndarray, list[float]]:
    rows, idx = [], []
    for j, col in enumerate(cols):
        for b, _m in col:
            rows.append(b)
            idx.append(j)
    a = csc_matrix((-np.ones(len(rows)), (rows, idx)), shape=(n_boxes, len(cols)))
    res = linprog(np.ones(len(cols)), A_ub=a, b_ub=-np.ones(n_boxes), bounds=(0, None), method="highs")
    return float(res.fun), -np.asarray(res.ineqlin.marginals), [float(v) for v in res.x]


def _column_of(step: Sequence[tuple[int, Sequence[int]]], boxes: Sequence[int], lifters: Sequence[int]) -> tuple:
    """A plan step (weights with lifter indices) as a column over box indices."""
    free: dict[int, list[int]] = {}
    for b, w in enumerate(boxes):
        free.setdefault(w, []).append(b)
    col = []
    for w, group in step:
        col.append((free[w].pop(), sum(1 << j for j in group)))
    return tuple(sorted(col))


def cover_with_columns(
    columns: Sequence[tuple], boxes: Sequence[int], lifters: Sequence[int], steps: int, budget_s: float | None
) -> list[list[tuple[int, list[int]]]] | None:
    """A plan of at most `steps` generated columns covering every box (CP-SAT), or None if none is
    found in time; a box covered twice is lifted in its first column only."""
    from ortools.sat.python import cp_model

    model = cp_model.CpModel()
    use = [model.new_bool_var(f"c{j}") for j in range(len(columns))]
    for b in range(len(boxes)):
        model.add_bool_or([use[j] for j, col in enumerate(columns) if any(i == b for i, _m in col)])
    model.add(sum(use) <= steps)
    solver = cp_model.CpSolver()
    solver.parameters.num_workers = 1
    if budget_s is not None:
        solver.parameters.max_time_in_seconds = max(0.01, budget_s)
    if solver.solve(model) not in (cp_model.FEASIBLE, cp_model.OPTIMAL):
        return None
    done: set[int] = set()
    plan = []
    for j, col in enumerate(columns):
        if not solver.value(use[j]):
            continue
        step = [(boxes[b], [k for k in range(len(lifters)) if m >> k & 1]) for b, m in col if b not in done]
        done.update(b for b, _m in col)
        if step:
            plan.append(step)
    return plan


def dive(
    boxes: Sequence[int], lifters: Sequence[int], budget_s: float | None = 30.0
) -> list[list[tuple[int, list[int]]]] | None:
    """A plan by diving on the configuration LP: fix the most used column as a step, solve the LP
    again on the boxes left, repeat; None if time runs out first."""
    start = time.perf_counter()
    left = list(range(len(boxes)))
    plan: list[list[tuple[int, list[int]]]] = []
    carried: list[tuple] = []  # the parent LP's columns that avoid the fixed boxes, renumbered
    while left:
        rest = None if budget_s is None else budget_s - (time.perf_counter() - start)
        if rest is not None and rest <= 0:
            return None
        sub = [boxes[b] for b in left]
        cg = config_bound(sub, lifters, budget_s=rest, seed_columns=carried)
        j = max(range(len(cg.columns)), key=lambda k: (cg.usage[k], len(cg.columns[k])))
        col = cg.columns[j]
        plan.append([(sub[b], [k for k in range(len(lifters)) if m >> k & 1]) for b, m in col])
        taken = {b for b, _m in col}
        renumber = {i: new for new, i in enumerate(i for i in range(len(left)) if i not in taken)}
        carried = [
            tuple((renumber[b], m) for b, m in c) for c in cg.columns if not any(b in taken for b, _m in c)
        ]
        left = [b for i, b in enumerate(left) if i not in taken]
    return plan
