"""Lower bounds on the makespan that see interaction: robots that must cross one narrow gate take turns.

Gate rule (sound, with the validator's slack): every robot's centre must first reach the gate
segment G (the only free points of a wall's centre line), G is narrower than the separation s, and
the wall is 2h thick. When robot i first reaches G at tau_i, any robot j that has not yet reached it
is at least s from i and still on the near side, so it is at least D from every point of G, where
D = min(sqrt(s^2 - g^2), sqrt(h^2 + max(0, sqrt(s^2 - h^2) - g)^2)) (g = |G|; the first term for
positions in line with the gate, the second for positions beside the wall's face). So first
crossings are at least D / v apart; robot i cannot reach G before r_i (its free distance to G over
v) and needs q_i (free distance from G to its goal over v) after. The least makespan of that
single-gate schedule (exact, by dynamic programming over subsets) is a lower bound.
"""

from __future__ import annotations

import math
from collections.abc import Sequence


def gate_spacing(separation: float, gate_width: float, half_thickness: float) -> float:
    """Least distance D a waiting robot is from the gate when another robot first reaches it."""
    s, g, h = separation, gate_width, half_thickness
    if s <= g:
        return 0.0
    in_line = math.sqrt(s * s - g * g)
    beside = math.sqrt(h * h + max(0.0, math.sqrt(max(s * s - h * h, 0.0)) - g) ** 2) if s > h else h
    return min(in_line, beside)


def _feasible(releases: Sequence[float], tails: Sequence[float], spacing: float, makespan: float) -> bool:
    n = len(releases)
    deadline = [makespan - q for q in tails]
    last = [math.inf] * (1 << n)
    last[0] = -math.inf
    for subset in range(1 << n):
        t0 = last[subset]
        if t0 == math.inf:
            continue
        for j in range(n):
            if subset >> j & 1:
                continue
            t = releases[j] if subset == 0 else max(releases[j], t0 + spacing)
            if t <= deadline[j] + 1e-12 and t < last[subset | 1 << j]:
                last[subset | 1 << j] = t
    return last[-1] < math.inf


def turn_taking_bound(releases: Sequence[float], tails: Sequence[float], spacing: float) -> tuple[float, list[int]]:
    """Least makespan (to 1e-9, rounded down) of crossings at tau_i >= r_i, pairwise `spacing` apart,
    each robot done at tau_i + q_i; with the release-order crossing sequence as a planning hint."""
    n = len(releases)
    order = sorted(range(n), key=lambda i: (releases[i], -tails[i]))
    if n == 0:
        return 0.0, []
    lo = max(r + q for r, q in zip(releases, tails, strict=True))
    t, hi = -math.inf, -math.inf
    for i in order:
        t = releases[i] if t == -math.inf else max(releases[i], t + spacing)
        hi = max(hi, t + tails[i])
    if n > 12 or _feasible(releases, tails, spacing, lo):
        return lo, order
    for _ in range(60):
        mid = (lo + hi) / 2
        if _feasible(releases, tails, spacing, mid):
            hi = mid
        else:
            lo = mid
        if hi - lo < 1e-10:
            break
    return lo, order
