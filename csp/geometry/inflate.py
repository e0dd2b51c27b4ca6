"""Polygon inflation by a radius: an outer polygon containing the true Minkowski sum, and an inner one."""

from __future__ import annotations

import math

from shapely.geometry import Polygon as ShapelyPolygon

from csp.geometry.predicates import Polygon, _shape

QUAD_SEGS = 8


def inflate_outer(poly: Polygon | ShapelyPolygon, radius: float, quad_segs: int = QUAD_SEGS) -> ShapelyPolygon:
    """A polygon that contains the polygon's Minkowski sum with a disk of `radius`.

    A round buffer puts its vertices on the circle, so its chords cut inside it; buffering by
    radius / cos(half the chord angle) pushes every chord out to touch or clear the circle, so a
    path outside the result keeps at least `radius` from the polygon.
    """
    shape = _shape(poly)
    if radius <= 0:
        return shape
    grown = radius / math.cos(math.pi / (4 * quad_segs)) * (1 + 1e-9)
    return shape.buffer(grown, quad_segs=quad_segs)


def inflate_inner(poly: Polygon | ShapelyPolygon, radius: float, quad_segs: int = QUAD_SEGS) -> ShapelyPolygon:
    """A polygon contained in the Minkowski sum (round buffer, vertices on the circle): a relaxation."""
    shape = _shape(poly)
    return shape if radius <= 0 else shape.buffer(radius, quad_segs=quad_segs)
