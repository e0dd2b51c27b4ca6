"""Visibility graphs of inflated convex obstacles in a rectangular workspace, and shortest paths on them."""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence

import networkx as nx
import numpy as np
import shapely
from shapely.geometry import LineString, box
from shapely.ops import unary_union

from csp.geometry.inflate import inflate_inner, inflate_outer
from csp.geometry.predicates import Point, Polygon


def closest_point_in_rect(p: Sequence[float], rect: Sequence[float]) -> Point:
    """The point of rectangle [xmin, ymin, xmax, ymax] nearest to p."""
    return (min(max(p[0], rect[0]), rect[2]), min(max(p[1], rect[1]), rect[3]))


def rect_distance(p: Sequence[float], rect: Sequence[float]) -> float:
    return math.dist(p, closest_point_in_rect(p, rect))


class VisibilityGraph:
    """The visibility graph of the free space left for a disk's centre among inflated obstacles.

    `outer=True` inflates with polygons containing the true Minkowski sums (paths on it are
    always collision-free); `outer=False` inflates with inscribed polygons and ignores the
    workspace walls, a relaxation whose shortest paths are lower bounds.
    """

    def __init__(self, obstacles: Sequence[Polygon], margin: float, workspace: Sequence[float],
                 outer: bool = True, extra_points: Sequence[Sequence[float]] = ()):
        inflate = inflate_outer if outer else inflate_inner
        blocked = unary_union([inflate(p, margin) for p in obstacles]) if obstacles else shapely.Polygon()
        xmin, ymin, xmax, ymax = workspace
        if outer:
            region = box(xmin + margin, ymin + margin, xmax - margin, ymax - margin)
        else:
            pad = 10.0 * max(xmax - xmin, ymax - ymin)
            region = box(xmin - pad, ymin - pad, xmax + pad, ymax + pad)
        self.free = region.difference(blocked)
        shapely.prepare(self.free)
        points, prev, nxt = self._ring_vertices(self.free)
        for q in extra_points:
            if self.contains(q):
                points.append((float(q[0]), float(q[1])))
                prev.append(None)
                nxt.append(None)
        self.points = points
        self._prev, self._next = prev, nxt
        self.graph = nx.Graph()
        for i, p in enumerate(points):
            self.graph.add_node(i, pos=p)
        for i, j, d in self._visible_pairs():
            self.graph.add_edge(i, j, weight=d)

    @staticmethod
    def _ring_vertices(free) -> tuple[list[Point], list[Point | None], list[Point | None]]:
        points: list[Point] = []
        prev: list[Point | None] = []
        nxt: list[Point | None] = []
        parts = getattr(free, "geoms", [free])
        for part in parts:
            if part.is_empty:
                continue
            for ring in [part.exterior, *part.interiors]:
                coords = [(float(x), float(y)) for x, y in ring.coords[:-1]]
                m = len(coords)
                for k, c in enumerate(coords):
                    points.append(c)
                    prev.append(coords[k - 1])
                    nxt.append(coords[(k + 1) % m])
        return points, prev, nxt

    def contains(self, p: Sequence[float]) -> bool:
        """Whether a centre position lies in the free space (boundary included)."""
        return bool(self.free.covers(shapely.Point(p[0], p[1])))

    def _tangent(self, i: int, other: Point) -> bool:
        # A shortest path bends only at a vertex where the obstacle lies wholly on one side of it.
        a, b = self._prev[i], self._next[i]
        if a is None or b is None:
            return True
        ux, uy = self.points[i]
        dx, dy = other[0] - ux, other[1] - uy
        c1 = dx * (a[1] - uy) - dy * (a[0] - ux)
        c2 = dx * (b[1] - uy) - dy * (b[0] - ux)
        return c1 * c2 >= -1e-12

    def visible(self, p: Sequence[float], q: Sequence[float]) -> bool:
        """Whether segment pq lies in the free space."""
        if p[0] == q[0] and p[1] == q[1]:
            return self.contains(p)
        return bool(self.free.covers(LineString([tuple(p), tuple(q)])))

    def _tangent_mask(self, ii: np.ndarray, others: np.ndarray) -> np.ndarray:
        # Vectorised `_tangent` for vertices ii looking at points `others`.
        pts = np.asarray(self.points, dtype=float)
        nan = (np.nan, np.nan)
        prev = np.asarray([a if a is not None else nan for a in self._prev], dtype=float)
        nxt = np.asarray([b if b is not None else nan for b in self._next], dtype=float)
        u, a, b = pts[ii], prev[ii], nxt[ii]
        d = others - u
        c1 = d[:, 0] * (a[:, 1] - u[:, 1]) - d[:, 1] * (a[:, 0] - u[:, 0])
        c2 = d[:, 0] * (b[:, 1] - u[:, 1]) - d[:, 1] * (b[:, 0] - u[:, 0])
        return np.isnan(a[:, 0]) | (c1 * c2 >= -1e-12)

    def _visible_pairs(self) -> list[tuple[int, int, float]]:
        pts = np.asarray(self.points, dtype=float)
        n = len(pts)
        if n < 2:
            return []
        ii, jj = np.triu_indices(n, k=1)
        keep = self._tangent_mask(ii, pts[jj]) & self._tangent_mask(jj, pts[ii])
        ii, jj = ii[keep], jj[keep]
        if ii.size == 0:
            return []
        lines = shapely.linestrings(np.stack([pts[ii], pts[jj]], axis=1))
        ok = shapely.covers(self.free, lines)
        lengths = np.hypot(*(pts[ii] - pts[jj]).T)
        return [(int(i), int(j), float(d)) for i, j, d, good in zip(ii, jj, lengths, ok, strict=True) if good]

    def neighbours_of_point(self, p: Sequence[float]) -> list[int]:
        """Graph vertices visible from an arbitrary point that a shortest path could turn at."""
        cand = [i for i in range(len(self.points)) if self._tangent(i, (p[0], p[1]))]
        if not cand:
            return []
        lines = shapely.linestrings([[tuple(p), self.points[i]] for i in cand])
        ok = shapely.covers(self.free, lines)
        return [i for i, good in zip(cand, ok, strict=True) if good]

    def distances_from(self, p: Sequence[float]) -> tuple[dict[int, float], dict[int, list[int]]]:
        """Shortest free-space distances and paths (vertex lists) from point p to every vertex."""
        g = self.graph.copy()
        g.add_node("s", pos=(p[0], p[1]))
        for i in self.neighbours_of_point(p):
            g.add_edge("s", i, weight=math.dist(p, self.points[i]))
        dist, paths = nx.single_source_dijkstra(g, "s", weight="weight")
        dist.pop("s", None)
        paths.pop("s", None)
        return dist, {k: v[1:] for k, v in paths.items()}

    def rect_exit(self, p: Sequence[float], rect: Sequence[float]) -> Point | None:
        """The nearest point of the rectangle reachable from p in a straight free line, or None.

        The nearest visible point is the rectangle's nearest point, else the nearest point of one
        of its edges, else it lies on a shadow edge through an obstacle vertex (left to the caller's
        vertex terms).
        """
        xmin, ymin, xmax, ymax = rect
        edges = [((xmin, ymin), (xmax, ymin)), ((xmax, ymin), (xmax, ymax)),
                 ((xmax, ymax), (xmin, ymax)), ((xmin, ymax), (xmin, ymin))]
        cands = [closest_point_in_rect(p, rect)] + [closest_point_in_rect(p, (min(a[0], b[0]), min(a[1], b[1]),
                                                                              max(a[0], b[0]), max(a[1], b[1])))
                                                    for a, b in edges]
        for c in sorted(cands, key=lambda c: math.dist(p, c)):
            if self.visible(p, c):
                return c
        return None

    def rect_exits(self, points: Sequence[Sequence[float]], rect: Sequence[float]) -> list[Point | None]:
        """`rect_exit` for many points at once (one vectorised visibility test)."""
        xmin, ymin, xmax, ymax = rect
        edges = [(xmin, ymin, xmax, ymin), (xmax, ymin, xmax, ymax), (xmin, ymax, xmax, ymax), (xmin, ymin, xmin, ymax)]
        cands: list[list[Point]] = []
        for p in points:
            cs = [closest_point_in_rect(p, rect)] + [closest_point_in_rect(p, e) for e in edges]
            cands.append(sorted(cs, key=functools.partial(math.dist, p)))
        flat = [(tuple(p), c) for p, cs in zip(points, cands, strict=True) for c in cs]
        lines = shapely.linestrings([[a, b] if a != b else [a, (b[0] + 1e-12, b[1])] for a, b in flat])
        ok = shapely.covers(self.free, lines)
        out: list[Point | None] = []
        for k in range(len(points)):
            hits = [flat[5 * k + j][1] for j in range(5) if ok[5 * k + j]]
            out.append(hits[0] if hits else None)
        return out

    def shortest_path_to_rect(self, start: Sequence[float], rect: Sequence[float]) -> tuple[float, list[Point]] | None:
        """Shortest collision-free polyline from start to a point of rectangle `rect`, or None."""
        best: tuple[float, list[Point]] | None = None
        g = self.rect_exit(start, rect)
        if g is not None:
            best = (math.dist(start, g), [(start[0], start[1]), g])
        dist, paths = self.distances_from(start)
        for v, d in sorted(dist.items(), key=lambda kv: kv[1] + rect_distance(self.points[kv[0]], rect)):
            pv = self.points[v]
            if best is not None and d + rect_distance(pv, rect) >= best[0] - 1e-12:
                break
            gv = self.rect_exit(pv, rect)
            if gv is None:
                continue
            total = d + math.dist(pv, gv)
            if best is None or total < best[0] - 1e-12:
                route = [(start[0], start[1])] + [self.points[k] for k in paths[v]]
                if gv != pv:
                    route.append(gv)
                best = (total, route)
        return best

    def lower_bound_to_rect(self, start: Sequence[float], rect: Sequence[float]) -> float:
        """A lower bound on the free-space distance from start to the rectangle.

        A path's last straight stretch leaves the start (bounded by the nearest visible rectangle
        point) or a vertex (bounded by the vertex's distance plus its straight distance to the
        rectangle).
        """
        dist, _paths = self.distances_from(start)
        terms = [d + rect_distance(self.points[v], rect) for v, d in dist.items()]
        g = self.rect_exit(start, rect)
        if g is not None:
            terms.append(math.dist(start, g))
        return min(terms) if terms else math.inf
