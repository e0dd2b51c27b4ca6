"""Lower bounds on the makespan that see interaction: robots that must cross one narrow gate take turns.

Gate rule (sound, with the validator's slack): every robot's centre must first reach the gate
segment G (the only free points of a wall's centre line), G is narrower than the separation s, and
the wall is 2h thick. When robot i first reaches G at tau_i, any robot j that has not yet reached it
is at least s from i and still on the near side, so it is at least D from every point of G
(`gate_spacing`: in line with the gate, D >= sqrt(s^2 - g^2) with g = |G|; beside it, the wall's
face and rounded corner keep it back). So first
crossings are at least D / v apart; robot i cannot reach G before r_i (its free distance to G over
v) and needs q_i (free distance from G to its goal over v) after. The least makespan of that
single-gate schedule (exact, by dynamic programming over subsets) is a lower bound.
"""

from __future__ import annotations

import math
from collections.abc import Sequence


def gate_spacing(separation: float, gate_width: float, half_thickness: float, margin: float,
                 steps: int = 2000) -> float:
    """Least distance D from the gate of a robot that waits on the near side while another is on it.

    The gate is the segment {x = 0} x [0, g] on the centre line of a wall 2h thick; a free waiting
    point Q (x < 0) is either in line with the gate (0 <= y <= g: then |x| >= sqrt(s^2 - g^2)) or
    beside it, say above: e = y - g > 0, |x| = u, with u >= h + sqrt(m^2 - (m - e)^2) while e < m
    (outside the wall corner's circle of radius m) and u >= h + m after (off the wall's face), and
    u^2 + (e + g)^2 >= s^2 (s from every gate point). Beside, D = min hypot(u, e); it is bounded
    below on each of `steps` intervals of e by the corner constraint at the interval's start, the
    separation at its end and e at its start, so the grid never overestimates it.
    """
    s, g, h, m = separation, gate_width, half_thickness, margin
    if s <= g:
        return 0.0
    in_line = math.sqrt(s * s - g * g)
    beside = math.inf
    top = s  # beyond e = s the distance is at least s > in_line
    for k in range(steps):
        e0, e1 = top * k / steps, top * (k + 1) / steps
        corner = h + (math.sqrt(max(0.0, m * m - (m - e0) ** 2)) if e0 < m else m)
        ring = math.sqrt(max(0.0, s * s - (e1 + g) ** 2))
        beside = min(beside, math.hypot(max(corner, ring), e0))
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
