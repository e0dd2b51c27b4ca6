"""Random scene pieces for the motion task generators: convex obstacles and spaced points."""

from __future__ import annotations

import math
import random
from collections.abc import Sequence

import shapely
from shapely.geometry.polygon import orient

SHAPES = ("rectangle", "triangle", "pentagon")


def convex_obstacle(rng: random.Random, kind: str, cx: float, cy: float, size: float) -> list[list[float]]:
    """A rotated rectangle, triangle or regular pentagon of about `size` metres, CCW, 3 decimals."""
    angle = rng.uniform(0, math.pi)
    if kind == "rectangle":
        w, h = size, size * rng.uniform(0.35, 0.8)
        local = [(-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2)]
    else:
        n = 3 if kind == "triangle" else 5
        rad = size / 2 * (1.15 if n == 3 else 1.0)
        local = [(rad * math.cos(2 * math.pi * k / n), rad * math.sin(2 * math.pi * k / n)) for k in range(n)]
    ca, sa = math.cos(angle), math.sin(angle)
    pts = [(round(cx + ca * x - sa * y, 3), round(cy + sa * x + ca * y, 3)) for x, y in local]
    poly = orient(shapely.Polygon(pts), sign=1.0)
    return [[x, y] for x, y in poly.exterior.coords[:-1]]


def place_obstacles(rng: random.Random, count: int, band: tuple[float, float, float, float],
                    size: tuple[float, float], gap: float, keep_clear: Sequence[shapely.Geometry] = (),
                    tries: int = 400) -> list[list[list[float]]]:
    """`count` obstacles inside `band`, pairwise at least `gap` apart and off the `keep_clear` areas."""
    placed: list[shapely.Polygon] = []
    area = shapely.box(*band)
    out: list[list[list[float]]] = []
    for _ in range(tries):
        if len(out) == count:
            break
        kind = SHAPES[rng.randrange(len(SHAPES))]
        s = rng.uniform(*size)
        cx, cy = rng.uniform(band[0] + s / 2, band[2] - s / 2), rng.uniform(band[1] + s / 2, band[3] - s / 2)
        verts = convex_obstacle(rng, kind, cx, cy, s)
        poly = shapely.Polygon(verts)
        if not area.covers(poly):
            continue
        if any(poly.distance(p) < gap for p in placed) or any(poly.distance(g) < gap for g in keep_clear):
            continue
        placed.append(poly)
        out.append(verts)
    return out


def spaced_values(rng: random.Random, count: int, lo: float, hi: float, spacing: float) -> list[float] | None:
    """`count` values in [lo, hi], pairwise at least `spacing` apart, in random order, 2 decimals.

    Sorted uniform draws over the slack, each shifted by its rank times the spacing, are spaced by
    construction; the rounding keeps the spacing because the slack is rounded down first.
    """
    slack = hi - lo - (count - 1) * spacing
    if slack < 0:
        return None
    draws = sorted(math.floor(rng.uniform(0, slack) * 100) / 100 for _ in range(count))
    values = [round(lo + d + k * spacing, 2) for k, d in enumerate(draws)]
    rng.shuffle(values)
    return values


def spaced_points(rng: random.Random, count: int, area: tuple[float, float, float, float], spacing: float,
                  tries: int = 400) -> list[tuple[float, float]] | None:
    """`count` points in `area`, pairwise at least `spacing` apart, rounded to 2 decimals."""
    pts: list[tuple[float, float]] = []
    for _ in range(tries):
        if len(pts) == count:
            return pts
        p = (round(rng.uniform(area[0], area[2]), 2), round(rng.uniform(area[1], area[3]), 2))
        if all(math.dist(p, q) >= spacing for q in pts):
            pts.append(p)
    return pts if len(pts) == count else None
