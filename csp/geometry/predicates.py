"""Exact predicates: a disk swept along a segment against polygons and the workspace, and two moving disks."""

from __future__ import annotations

import math
from collections.abc import Sequence

from shapely.geometry import LineString
from shapely.geometry import Point as ShapelyPoint
from shapely.geometry import Polygon as ShapelyPolygon
from shapely.ops import nearest_points

Point = tuple[float, float]
Polygon = Sequence[Sequence[float]]


def _shape(poly: Polygon | ShapelyPolygon) -> ShapelyPolygon:
    return poly if isinstance(poly, ShapelyPolygon) else ShapelyPolygon([tuple(v) for v in poly])


def segment_polygon_distance(p: Sequence[float], q: Sequence[float], poly: Polygon | ShapelyPolygon) -> float:
    """Least distance between segment pq and a polygon (0 when they meet); GEOS computes it exactly."""
    shape = _shape(poly)
    if math.dist(p, q) == 0.0:
        return float(shape.distance(ShapelyPoint(p)))
    return float(shape.distance(LineString([tuple(p), tuple(q)])))


def point_polygon_distance(p: Sequence[float], poly: Polygon | ShapelyPolygon) -> float:
    """Distance from a point to a polygon (0 inside)."""
    return float(_shape(poly).distance(ShapelyPoint(p)))


def swept_disk_hits_polygon(p: Sequence[float], q: Sequence[float], radius: float, poly: Polygon | ShapelyPolygon,
                            clearance: float = 0.0, tol: float = 1e-9) -> bool:
    """True when a disk of `radius` moving from p to q comes closer than `clearance` to the polygon.

    The swept disk is the segment buffered by the radius, so the test is the segment-polygon distance.
    """
    return segment_polygon_distance(p, q, poly) < radius + clearance - tol


def first_contact(p: Sequence[float], q: Sequence[float], limit: float, poly: Polygon | ShapelyPolygon,
                  iterations: int = 60) -> float | None:
    """Smallest fraction s in [0, 1] where point p + s (q - p) is closer than `limit` to a convex polygon.

    The distance to a convex set is convex along a line, so the violating fractions form one
    interval; its start is found by bisection between s = 0 and a violating fraction.
    """
    shape = _shape(poly)
    line_point = lambda s: (p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]))  # noqa: E731
    if shape.distance(ShapelyPoint(p)) < limit:
        return 0.0
    if segment_polygon_distance(p, q, shape) >= limit:
        return None
    # The closest point of the segment to the polygon violates; bisect towards p.
    line = LineString([tuple(p), tuple(q)])
    near = nearest_points(line, shape)[0]
    length = math.dist(p, q)
    hi = math.dist(p, (near.x, near.y)) / length if length > 0 else 0.0
    lo = 0.0
    for _ in range(iterations):
        mid = (lo + hi) / 2
        if shape.distance(ShapelyPoint(line_point(mid))) < limit:
            hi = mid
        else:
            lo = mid
    return hi


def moving_disks_min_distance(a0: Sequence[float], a1: Sequence[float], b0: Sequence[float],
                              b1: Sequence[float], t0: float, t1: float) -> tuple[float, float]:
    """Least centre distance of two points moving linearly from a0/b0 at t0 to a1/b1 at t1, and its time.

    The relative position is linear in time, so its squared length is a quadratic minimised in
    closed form and clamped to the interval.
    """
    dx0, dy0 = a0[0] - b0[0], a0[1] - b0[1]
    dx1, dy1 = a1[0] - b1[0], a1[1] - b1[1]
    vx, vy = dx1 - dx0, dy1 - dy0
    vv = vx * vx + vy * vy
    s = 0.0 if vv == 0.0 else min(1.0, max(0.0, -(dx0 * vx + dy0 * vy) / vv))
    dist = math.hypot(dx0 + s * vx, dy0 + s * vy)
    return dist, t0 + s * (t1 - t0)


def disk_in_workspace(p: Sequence[float], q: Sequence[float], radius: float, workspace: Sequence[float],
                      tol: float = 1e-9) -> bool:
    """True when a disk moving from p to q stays inside the workspace rectangle [xmin, ymin, xmax, ymax].

    The rectangle shrunk by the radius is convex, so both endpoints inside it suffice.
    """
    xmin, ymin, xmax, ymax = workspace
    return all(xmin + radius - tol <= x <= xmax - radius + tol and ymin + radius - tol <= y <= ymax - radius + tol
               for x, y in (p, q))
