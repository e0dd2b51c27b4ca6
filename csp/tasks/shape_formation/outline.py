"""Outlines of Shape Formation targets: length, arc-length parameter, distance and points along them."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from shapely.geometry import LinearRing, LineString, Point, Polygon
from shapely.geometry.base import BaseGeometry


@dataclass(frozen=True)
class Outline:
    """One target outline: a circle (analytic), a closed polygon ring or an open segment (shapely).

    The arc-length parameter starts at angle 0 (the +x direction) for circles and runs
    counter-clockwise, starts at the first vertex for polygons and at `start` for lines.
    """

    kind: str
    closed: bool
    length: float
    center: tuple[float, float] = (0.0, 0.0)
    radius: float = 0.0
    curve: LinearRing | LineString | None = None

    @property
    def polyline(self) -> LinearRing | LineString:
        """The polygon's ring or the line's segment (a circle has none: it is computed exactly)."""
        if self.curve is None:
            raise ValueError("a circle outline has no polyline")
        return self.curve

    @classmethod
    def circle(cls, center: tuple[float, float], radius: float) -> Outline:
        return cls("circle", True, 2 * math.pi * radius, center=(center[0], center[1]), radius=radius)

    @classmethod
    def polygon(cls, vertices: list[tuple[float, float]]) -> Outline:
        ring = LinearRing(vertices)
        return cls("polygon", True, ring.length, curve=ring)

    @classmethod
    def line(cls, start: tuple[float, float], end: tuple[float, float]) -> Outline:
        seg = LineString([start, end])
        return cls("line", False, seg.length, curve=seg)

    def distance(self, p: tuple[float, float]) -> float:
        """Euclidean distance from `p` to the outline (not to the filled shape)."""
        if self.kind == "circle":
            return abs(math.hypot(p[0] - self.center[0], p[1] - self.center[1]) - self.radius)
        return self.polyline.distance(Point(p))

    def project(self, p: tuple[float, float]) -> float:
        """Arc-length parameter of the outline point nearest to `p`."""
        if self.kind == "circle":
            angle = math.atan2(p[1] - self.center[1], p[0] - self.center[0]) % (2 * math.pi)
            return angle * self.radius
        return self.polyline.project(Point(p))

    def point_at(self, s: float) -> tuple[float, float]:
        """The outline point at arc-length parameter `s` (wrapped on closed outlines)."""
        if self.closed:
            s = s % self.length
        if self.kind == "circle":
            a = s / self.radius
            return (self.center[0] + self.radius * math.cos(a), self.center[1] + self.radius * math.sin(a))
        q = self.polyline.interpolate(s)
        return (q.x, q.y)

    def points_at(self, s: np.ndarray) -> np.ndarray:
        """Vectorised `point_at`: an array of arc parameters to an array of points (shape + (2,))."""
        s = np.asarray(s, dtype=np.float64)
        if self.closed:
            s = np.mod(s, self.length)
        if self.kind == "circle":
            a = s / self.radius
            return np.stack([self.center[0] + self.radius * np.cos(a), self.center[1] + self.radius * np.sin(a)], -1)
        pts = np.asarray(self.polyline.coords, dtype=np.float64)
        seg = np.hypot(*(pts[1:] - pts[:-1]).T)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
        frac = np.clip((s - cum[k]) / seg[k], 0.0, 1.0)[..., None]
        return pts[k] + frac * (pts[k + 1] - pts[k])

    def region(self) -> BaseGeometry:
        """The filled shape (disk, polygon or segment), used to keep shapes apart."""
        if self.kind == "circle":
            return Point(self.center).buffer(self.radius, quad_segs=32)
        if self.kind == "polygon":
            return Polygon(self.polyline.coords)
        return self.polyline

    def gaps(self, params: list[float]) -> list[float]:
        """Gaps between neighbours along the outline for boxes at arc parameters `params`
        (cyclic on closed outlines, so n boxes give n gaps; n - 1 gaps on a line)."""
        s = sorted(params)
        if len(s) < 2:
            return []
        gaps = [b - a for a, b in zip(s, s[1:], strict=False)]
        if self.closed:
            gaps.append(self.length - s[-1] + s[0])
        return gaps

    def even_gap(self, n: int) -> float:
        """The gap between neighbours when n boxes are spread evenly (a line's ends both hold a box)."""
        if n < 2:
            return self.length
        return self.length / (n if self.closed else n - 1)
