"""Timed piecewise-linear trajectories: positions over time and exact pairwise separation checks."""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence

from csp.geometry.predicates import moving_disks_min_distance

Waypoint = Sequence[float]  # (x, y, t)


def position_at(traj: Sequence[Waypoint], t: float) -> tuple[float, float]:
    """Position at time t: linear between waypoints, resting at the first before it and at the last after."""
    return _position(traj, [w[2] for w in traj], t)


def _position(traj: Sequence[Waypoint], times: Sequence[float], t: float) -> tuple[float, float]:
    """`position_at` with the waypoints' times listed once by the caller (`times[k] == traj[k][2]`)."""
    if t <= times[0]:
        return (traj[0][0], traj[0][1])
    if t >= times[-1]:
        return (traj[-1][0], traj[-1][1])
    k = bisect.bisect_right(times, t) - 1
    a, b = traj[k], traj[k + 1]
    s = (t - a[2]) / (b[2] - a[2])
    return (a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]))


def segment_index_at(traj: Sequence[Waypoint], t: float) -> int:
    """0-based index of the segment moving at time t (the last one after the end)."""
    times = [w[2] for w in traj]
    return max(0, min(len(traj) - 2, bisect.bisect_right(times, t) - 1))


def _first_time_below(a0, a1, b0, b1, t0: float, t1: float, limit: float) -> float:
    # Solve |d0 + s v| = limit for the earliest s in [0, 1]; the caller knows the minimum is below it.
    dx0, dy0 = a0[0] - b0[0], a0[1] - b0[1]
    vx, vy = (a1[0] - b1[0]) - dx0, (a1[1] - b1[1]) - dy0
    c = dx0 * dx0 + dy0 * dy0 - limit * limit
    if c < 0:
        return t0
    qa, qb = vx * vx + vy * vy, 2 * (dx0 * vx + dy0 * vy)
    disc = max(0.0, qb * qb - 4 * qa * c)
    s = (-qb - math.sqrt(disc)) / (2 * qa) if qa > 0 else 0.0
    return t0 + min(1.0, max(0.0, s)) * (t1 - t0)


def first_separation_violation(a: Sequence[Waypoint], b: Sequence[Waypoint], limit: float, t_from: float = 0.0,
                               t_to: float = math.inf, tol: float = 1e-9) -> tuple[float, float] | None:
    """Earliest time in [t_from, t_to] at which the centres come closer than `limit`, with the least distance.

    Between merged waypoint times both motions are linear, so each interval is checked in closed form.
    Returns (time, distance) or None when they stay at least `limit` apart.
    """
    end = min(t_to, max(a[-1][2], b[-1][2]))
    ta, tb = [w[2] for w in a], [w[2] for w in b]  # listed once: every position below is looked up in them
    times = sorted({t_from, max(t_from, min(end, t_to))} | {t for t in ta if t_from < t < end}
                   | {t for t in tb if t_from < t < end})
    if len(times) == 1:
        times.append(times[0])
    for t0, t1 in zip(times, times[1:], strict=False):
        pa0, pa1 = _position(a, ta, t0), _position(a, ta, t1)
        pb0, pb1 = _position(b, tb, t0), _position(b, tb, t1)
        dist, _t = moving_disks_min_distance(pa0, pa1, pb0, pb1, t0, t1)
        if dist < limit - tol:
            return _first_time_below(pa0, pa1, pb0, pb1, t0, t1, limit), dist
    # After both have stopped they rest; the last interval's end already covers that distance.
    return None


def least_separation(a: Sequence[Waypoint], b: Sequence[Waypoint]) -> float:
    """Least centre distance of two timed trajectories over all time (both rest at their ends), in
    closed form on every interval between merged waypoint times, vectorised."""
    import numpy as np

    return least_separation_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))


def least_separation_arrays(pa, pb) -> float:
    """`least_separation` on (n, 3) float arrays of [x, y, t] rows."""
    import numpy as np

    ts = np.union1d(pa[:, 2], pb[:, 2])
    dx = np.interp(ts, pa[:, 2], pa[:, 0]) - np.interp(ts, pb[:, 2], pb[:, 0])
    dy = np.interp(ts, pa[:, 2], pa[:, 1]) - np.interp(ts, pb[:, 2], pb[:, 1])
    if len(ts) == 1:
        return float(math.hypot(dx[0], dy[0]))
    vx, vy = np.diff(dx), np.diff(dy)
    vv = vx * vx + vy * vy
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(vv > 0, np.clip(-(dx[:-1] * vx + dy[:-1] * vy) / vv, 0.0, 1.0), 0.0)
    d = np.hypot(dx[:-1] + s * vx, dy[:-1] + s * vy)
    return float(min(d.min(), math.hypot(dx[-1], dy[-1])))
