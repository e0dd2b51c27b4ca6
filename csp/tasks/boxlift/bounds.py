"""BoxLift lower bounds on the number of steps, and the lifter-group enumeration they share with CP-SAT."""

from __future__ import annotations

import itertools
import math
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linprog


@dataclass(frozen=True)
class Aggregate:
    """An instance with identical boxes and identical lifters merged into types with counts."""

    weights: tuple[int, ...]  # distinct box weights, heaviest first
    box_counts: tuple[int, ...]
    caps: tuple[int, ...]  # distinct lifter capacities, strongest first
    lifter_counts: tuple[int, ...]
    groups: tuple[tuple[tuple[int, ...], ...], ...]  # per weight: minimal lifter-type count vectors
    lifter_indices: tuple[tuple[int, ...], ...]  # per capacity type: the lifters' indices, in list order

    @property
    def total_cap(self) -> int:
        return sum(c * n for c, n in zip(self.caps, self.lifter_counts, strict=True))


def aggregate(boxes: Sequence[int], lifters: Sequence[int]) -> Aggregate:
    """Merge identical boxes and lifters; list, per box weight, the minimal lifter groups that carry it.

    A group is minimal when dropping any one lifter leaves too little capacity: a larger group is
    never needed, since a lifter that is not needed can simply stay idle."""
    box_count = Counter(boxes)
    lifter_count = Counter(lifters)
    weights = tuple(sorted(box_count, reverse=True))
    caps = tuple(sorted(lifter_count, reverse=True))
    counts = tuple(lifter_count[c] for c in caps)
    vectors = list(itertools.product(*(range(n + 1) for n in counts)))
    groups = []
    for w in weights:
        minimal = []
        for v in vectors:
            cap = sum(k * c for k, c in zip(v, caps, strict=True))
            if cap >= w and all(cap - c < w for k, c in zip(v, caps, strict=True) if k):
                minimal.append(v)
        groups.append(tuple(minimal))
    indices = tuple(tuple(j for j, c in enumerate(lifters) if c == cap) for cap in caps)
    return Aggregate(weights, tuple(box_count[w] for w in weights), caps, counts, tuple(groups), indices)


def group_cap(agg: Aggregate, vector: Sequence[int]) -> int:
    return sum(k * c for k, c in zip(vector, agg.caps, strict=True))


def simple_bounds(agg: Aggregate) -> dict[str, int]:
    """Cheap counting bounds: total weight, effective weight (least group capacity per box), lifters
    needed per box, and boxes that need more than half of the lifters (two never share a step)."""
    n_lifters = sum(agg.lifter_counts)
    total_w = sum(w * c for w, c in zip(agg.weights, agg.box_counts, strict=True))
    eff = sum(min(group_cap(agg, g) for g in gs) * c for gs, c in zip(agg.groups, agg.box_counts, strict=True))
    need = sum(min(sum(g) for g in gs) * c for gs, c in zip(agg.groups, agg.box_counts, strict=True))
    big = sum(
        c for gs, c in zip(agg.groups, agg.box_counts, strict=True) if 2 * min(sum(g) for g in gs) > n_lifters
    )
    return {
        "total_weight": math.ceil(total_w / agg.total_cap),
        "effective_weight": math.ceil(eff / agg.total_cap),
        "lifters_needed": math.ceil(need / n_lifters),
        "big_boxes": big,
    }


def lp_bound(agg: Aggregate) -> float:
    """The lifter-time LP: each box spread fractionally over its minimal groups, each lifter busy at
    most T steps; its optimum T is a lower bound (it dominates the effective-weight and the
    lifters-needed bounds)."""
    cols = [(i, g) for i, gs in enumerate(agg.groups) for g in gs]
    n = len(cols) + 1  # last variable is T
    c = np.zeros(n)
    c[-1] = 1.0
    a_eq = np.zeros((len(agg.weights), n))
    for j, (i, _g) in enumerate(cols):
        a_eq[i, j] = 1.0
    b_eq = np.array(agg.box_counts, dtype=float)
    a_ub = np.zeros((len(agg.caps), n))
    for j, (_i, g) in enumerate(cols):
        a_ub[:, j] = g
    a_ub[:, -1] = -np.array(agg.lifter_counts, dtype=float)
    res = linprog(c, A_ub=a_ub, b_ub=np.zeros(len(agg.caps)), A_eq=a_eq, b_eq=b_eq, method="highs")
    return float(res.fun) if res.status == 0 else 0.0


def lower_bound(agg: Aggregate) -> tuple[int, str]:
    """The best of the bounds above, with the name of the one that gave it."""
    bounds = simple_bounds(agg)
    # A tiny tolerance keeps a float LP optimum such as 4.0000001 from rounding up to 5.
    bounds["lifter_time_lp"] = math.ceil(lp_bound(agg) - 1e-6)
    name = max(bounds, key=lambda k: (bounds[k], k == "lifter_time_lp"))
    return max(1, bounds[name]) if agg.weights else 0, name
