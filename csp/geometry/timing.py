"""Time parameterisation of a polyline at a speed limit."""

from __future__ import annotations

import math
from collections.abc import Sequence


def path_length(points: Sequence[Sequence[float]]) -> float:
    """Length of a polyline."""
    return sum(math.dist(a, b) for a, b in zip(points, points[1:], strict=False))


def time_parameterise(points: Sequence[Sequence[float]], v_max: float, t0: float = 0.0) -> list[tuple[float, float, float]]:
    """Timed waypoints [x, y, t] that follow the polyline at constant speed v_max from time t0.

    Repeated points are dropped so times strictly increase.
    """
    if v_max <= 0:
        raise ValueError("v_max must be positive")
    out = [(float(points[0][0]), float(points[0][1]), float(t0))]
    for x, y in points[1:]:
        px, py, pt = out[-1]
        d = math.hypot(x - px, y - py)
        if d > 0:
            out.append((float(x), float(y), pt + d / v_max))
    return out
