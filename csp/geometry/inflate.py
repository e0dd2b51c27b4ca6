"""Polygon inflation by a radius: an outer polygon containing the true Minkowski sum, and an inner one."""

from __future__ import annotations

import math

from shapely.geometry import Polygon as ShapelyPolygon

from csp.geometry.predicates import Polygon, _shape

QUAD_SEGS = 8


def inflate_outer(poly: Polygon | ShapelyPolygon, radius: float, quad_segs: int = QUAD_SEGS) -> ShapelyPolygon:
    """A polygon that contains the polygon's Minkowski sum with a disk of `radius`.

    A round buffer puts its vertices on the circle, so its chords cut inside it; buffering by
    radius / cos(half the chord angle), grown further until the boundary's exact distance to the
    polygon is at least `radius`, gives a polygon outside which every point keeps that distance.
    """
    shape = _shape(poly)
    if radius <= 0:
        return shape
    grown = radius / math.cos(math.pi / (4 * quad_segs)) * (1 + 1e-9)
    for _ in range(8):
        out = shape.buffer(grown, quad_segs=quad_segs)
        # GEOS may cut a wider chord where an arc meets an edge: measure the boundary's exact
        # distance to the polygon and grow until it is at least the radius.
        gap = shape.distance(out.exterior)
        if gap >= radius:
            return out
        grown *= radius / gap * (1 + 1e-9)
    raise ArithmeticError("polygon inflation did not converge")


def inflate_inner(poly: Polygon | ShapelyPolygon, radius: float, quad_segs: int = QUAD_SEGS) -> ShapelyPolygon:
    """A polygon contained in the Minkowski sum (round buffer, vertices on the circle): a relaxation."""
    shape = _shape(poly)
    return shape if radius <= 0 else shape.buffer(radius, quad_segs=quad_segs)
