"""Exact shortest paths of a disk among convex polygons: the tangent graph of the vertex circles.

A convex polygon inflated by a radius m is bounded by its edges pushed out by m and by arcs of
radius m around its vertices, so a shortest path of the disk's centre is made of straight
pieces tangent to those vertex circles and of arcs along them. The graph's nodes are tangent
points (circle to circle, start to circle, goal corner to circle) and the four axis-extreme
points of every circle, where a last straight piece perpendicular to a goal edge leaves; its
edges are free tangent segments and arcs between neighbouring nodes of a circle. Lengths are
exact (no polygonal approximation of the inflated obstacles).
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry.polygon import orient

from csp.geometry.predicates import Point, Polygon

TWO_PI = 2 * math.pi
ANGLE_TOL = 1e-9


@dataclass(frozen=True)
class Circle:
    """A vertex circle: centre, the angular window [start, start + span] where it bounds the inflated polygon."""

    centre: Point
    start: float
    span: float
    poly: int


@dataclass
class Piece:
    """One piece of a path: a straight segment (circle -1) or an arc of circle `circle` from a0 by sweep."""

    a: Point
    b: Point
    circle: int = -1
    a0: float = 0.0
    sweep: float = 0.0


@dataclass
class TangentPath:
    """A shortest path: its exact length and its pieces."""

    length: float
    pieces: list[Piece] = field(default_factory=list)


def _offset(circle: Circle, theta: float) -> float | None:
    # Offset of an angle inside the circle's window, or None outside it.
    d = (theta - circle.start) % TWO_PI
    if d <= circle.span + ANGLE_TOL:
        return min(d, circle.span)
    if d >= TWO_PI - ANGLE_TOL:
        return 0.0
    return None


def vertex_circles(polygons: Sequence[Polygon]) -> list[Circle]:
    """Every vertex circle of the polygons (made counter-clockwise), with its window of outward normals."""
    circles: list[Circle] = []
    for pi, poly in enumerate(polygons):
        ring = orient(shapely.Polygon([tuple(v) for v in poly]), sign=1.0).exterior.coords[:-1]
        pts = [(float(x), float(y)) for x, y in ring]
        n = len(pts)
        for k in range(n):
            a, v, b = pts[k - 1], pts[k], pts[(k + 1) % n]
            n_in = math.atan2(-(v[0] - a[0]), v[1] - a[1])
            n_out = math.atan2(-(b[0] - v[0]), b[1] - v[1])
            span = (n_out - n_in) % TWO_PI
            if 1e-12 < span < math.pi:
                circles.append(Circle(v, n_in, span, pi))
    return circles


class TangentGraph:
    """Shortest paths for a disk centre kept `margin` from convex polygons and inside `region`.

    `check_arcs=False` lets arcs pass other obstacles and the region's edges (a relaxation whose
    lengths are lower bounds); with True an arc near another obstacle is tested at 64 points.
    """

    def __init__(self, polygons: Sequence[Polygon], margin: float, region: Sequence[float],
                 check_arcs: bool = True, eps: float = 1e-9):
        self.margin, self.region, self.eps, self.check_arcs = margin, tuple(region), eps, check_arcs
        self.shapes = [shapely.Polygon([tuple(v) for v in p]) for p in polygons]
        for s in self.shapes:
            shapely.prepare(s)
        self.circles = vertex_circles(polygons)
        self._near = [self._circle_is_near(i) for i in range(len(self.circles))]
        # Static part: nodes from circle-circle tangents and axis extremes, segment edges between them.
        self.nodes: list[tuple[int, float]] = []  # (circle, angle offset in its window)
        self.points: list[Point] = []
        self.edges: dict[int, list[tuple[int, float]]] = {}
        self._node_at: dict[tuple[int, int], int] = {}
        self._static_segments()
        for ci in range(len(self.circles)):
            for k in range(4):
                self._node(ci, k * math.pi / 2)

    # -- primitives -----------------------------------------------------------------------------
    def _circle_is_near(self, ci: int) -> bool:
        c = self.circles[ci]
        m = self.margin
        x0, y0, x1, y1 = self.region
        if not (x0 + m <= c.centre[0] <= x1 - m and y0 + m <= c.centre[1] <= y1 - m):
            return True
        p = shapely.Point(c.centre)
        return any(j != c.poly and s.distance(p) < 2 * m for j, s in enumerate(self.shapes))

    def point_on(self, ci: int, theta: float) -> Point:
        c = self.circles[ci]
        return (c.centre[0] + self.margin * math.cos(theta), c.centre[1] + self.margin * math.sin(theta))

    def _in_region(self, p: Sequence[float]) -> bool:
        x0, y0, x1, y1 = self.region
        e = self.eps
        return x0 - e <= p[0] <= x1 + e and y0 - e <= p[1] <= y1 + e

    def _free_points(self, pts: Sequence[Point]) -> np.ndarray:
        if not pts:
            return np.zeros(0, dtype=bool)
        geoms = shapely.points(np.asarray(pts, dtype=float))
        ok = np.asarray([self._in_region(p) for p in pts], dtype=bool)
        for s in self.shapes:
            ok &= shapely.distance(geoms, s) >= self.margin - self.eps
        return ok

    def free_segments(self, segs: Sequence[tuple[Point, Point]]) -> np.ndarray:
        """Which segments keep the margin from every polygon and stay in the region (convex: endpoints suffice)."""
        if not segs:
            return np.zeros(0, dtype=bool)
        arr = np.asarray(segs, dtype=float)
        same = np.all(np.abs(arr[:, 0] - arr[:, 1]) < 1e-15, axis=1)
        arr[same, 1, 0] += 1e-12
        lines = shapely.linestrings(arr)
        ok = np.asarray([self._in_region(a) and self._in_region(b) for a, b in segs], dtype=bool)
        for s in self.shapes:
            ok &= shapely.distance(lines, s) >= self.margin - self.eps
        return ok

    def _node(self, ci: int, theta: float) -> int | None:
        off = _offset(self.circles[ci], theta)
        if off is None:
            return None
        key = (ci, round(off * 1e10))
        if key in self._node_at:
            return self._node_at[key]
        p = self.point_on(ci, self.circles[ci].start + off)
        if not self._free_points([p])[0]:
            self._node_at[key] = -1
            return None
        idx = len(self.points)
        self.nodes.append((ci, off))
        self.points.append(p)
        self.edges[idx] = []
        self._node_at[key] = idx
        return idx

    def _static_segments(self) -> None:
        m, circ = self.margin, self.circles
        cand: list[tuple[int, float, int, float]] = []
        for i in range(len(circ)):
            for j in range(i + 1, len(circ)):
                (xi, yi), (xj, yj) = circ[i].centre, circ[j].centre
                d = math.hypot(xj - xi, yj - yi)
                if d < 1e-12:
                    continue
                base = math.atan2(yj - yi, xj - xi)
                for sgn in (1, -1):  # outer tangents: same normal on both circles
                    th = base + sgn * math.pi / 2
                    cand.append((i, th, j, th))
                if d > 2 * m:  # inner tangents: opposite normals
                    beta = math.acos(2 * m / d)
                    for sgn in (1, -1):
                        th = base + sgn * beta
                        cand.append((i, th, j, th + math.pi))
        keep = [(i, ti, j, tj) for i, ti, j, tj in cand
                if _offset(circ[i], ti) is not None and _offset(circ[j], tj) is not None]
        segs = [(self.point_on(i, ti), self.point_on(j, tj)) for i, ti, j, tj in keep]
        for (i, ti, j, tj), good, (p, q) in zip(keep, self.free_segments(segs), segs, strict=True):
            if not good:
                continue
            a, b = self._node(i, ti), self._node(j, tj)
            if a is None or b is None:
                continue
            self._add(self.edges, a, b, math.dist(p, q))

    @staticmethod
    def _add(edges, a: int, b: int, w: float) -> None:
        edges.setdefault(a, []).append((b, w))
        edges.setdefault(b, []).append((a, w))

    def _point_tangents(self, p: Point) -> list[tuple[int, float]]:
        out = []
        for ci, c in enumerate(self.circles):
            dx, dy = p[0] - c.centre[0], p[1] - c.centre[1]
            d = math.hypot(dx, dy)
            if d <= self.margin:
                continue
            base, gamma = math.atan2(dy, dx), math.acos(self.margin / d)
            out += [(ci, base + gamma), (ci, base - gamma)]
        return out

    def _arc_free(self, ci: int, a: float, b: float) -> bool:
        if not self.check_arcs or not self._near[ci]:
            return True
        c = self.circles[ci]
        pts = [self.point_on(ci, c.start + a + (b - a) * k / 64) for k in range(65)]
        pts += [self.point_on(ci, k * math.pi / 2) for k in range(4)
                if (o := _offset(c, k * math.pi / 2)) is not None and a <= o <= b]
        return bool(np.all(self._free_points(pts)))

    # -- queries --------------------------------------------------------------------------------
    def _query_graph(self, sources: Sequence[Point], rect: Sequence[float]):
        """Static graph plus tangents from the sources and from the rectangle's corners, plus arcs
        and the last straight pieces into the rectangle; returns (edges, exits, source ids)."""
        n0 = len(self.points)
        edges = {k: list(v) for k, v in self.edges.items()}
        x0, y0, x1, y1 = rect
        corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        extra_segs: list[tuple[int, int, Point, Point]] = []  # (node, -1 - k source | corner marker, p, q)
        src_ids = []
        for p in sources:
            sid = len(self.points)
            self.points.append((p[0], p[1]))
            self.nodes.append((-1, 0.0))
            edges[sid] = []
            src_ids.append(sid)
            for ci, th in self._point_tangents(p):
                v = self._node(ci, th)
                if v is not None:
                    edges.setdefault(v, [])
                    extra_segs.append((sid, v, p, self.points[v]))
        exits: list[tuple[int, Point]] = []
        for corner in corners:
            for ci, th in self._point_tangents(corner):
                v = self._node(ci, th)
                if v is not None:
                    edges.setdefault(v, [])
                    exits.append((v, corner))
        for v in range(len(self.points)):
            if self.nodes[v][0] >= 0 and self._is_axis_extreme(v) or v in src_ids:
                exits.append((v, _closest_in_rect(self.points[v], rect)))
        for sid in src_ids:
            exits += [(sid, c) for c in corners]
        good = self.free_segments([(p, q) for _a, _b, p, q in extra_segs])
        for (a, b, p, q), ok in zip(extra_segs, good, strict=True):
            if ok:
                self._add(edges, a, b, math.dist(p, q))
        ok_exit = self.free_segments([(self.points[v], g) for v, g in exits])
        exit_len: dict[int, tuple[float, Point]] = {}
        for (v, g), ok in zip(exits, ok_exit, strict=True):
            if ok:
                d = math.dist(self.points[v], g)
                if v not in exit_len or d < exit_len[v][0]:
                    exit_len[v] = (d, g)
        # Arcs between neighbouring nodes on each circle.
        by_circle: dict[int, list[tuple[float, int]]] = {}
        for v in range(len(self.points)):
            ci, off = self.nodes[v]
            if ci >= 0 and v in edges or (ci >= 0 and v in exit_len):
                by_circle.setdefault(ci, []).append((off, v))
        for ci, items in by_circle.items():
            items.sort()
            for (oa, a), (ob, b) in zip(items, items[1:], strict=False):
                if ob - oa > 0 and self._arc_free(ci, oa, ob):
                    self._add(edges, a, b, self.margin * (ob - oa))
                elif ob - oa <= 0:
                    self._add(edges, a, b, 0.0)
        # Later queries reuse the tangent points found here (they lie on the circles), never the sources.
        self._trim(n0)
        return edges, exit_len, src_ids

    def _trim(self, n0: int) -> None:
        for v in range(n0, len(self.points)):
            if self.nodes[v][0] < 0:
                self.nodes[v] = (-2, 0.0)

    def _is_axis_extreme(self, v: int) -> bool:
        ci, off = self.nodes[v]
        th = (self.circles[ci].start + off) % (math.pi / 2)
        return min(th, math.pi / 2 - th) < 1e-9

    def shortest_path(self, start: Sequence[float], rect: Sequence[float]) -> TangentPath | None:
        """The exact shortest free path from `start` into rectangle `rect`, or None."""
        start = (float(start[0]), float(start[1]))
        edges, exits, (sid,) = self._query_graph([start], rect)
        dist = {sid: 0.0}
        prev: dict[int, int] = {}
        best: tuple[float, int] | None = None
        heap = [(0.0, sid)]
        done: set[int] = set()
        while heap:
            d, v = heapq.heappop(heap)
            if v in done:
                continue
            done.add(v)
            if best is not None and d >= best[0]:
                break
            if v in exits:
                total = d + exits[v][0]
                if best is None or total < best[0]:
                    best = (total, v)
            for u, w in edges.get(v, []):
                nd = d + w
                if nd < dist.get(u, math.inf) - 1e-15:
                    dist[u] = nd
                    prev[u] = v
                    heapq.heappush(heap, (nd, u))
        if best is None:
            return None
        chain = [best[1]]
        while chain[-1] != sid:
            chain.append(prev[chain[-1]])
        chain.reverse()
        pieces: list[Piece] = []
        for a, b in zip(chain, chain[1:], strict=False):
            ca, oa = self.nodes[a]
            cb, ob = self.nodes[b]
            if ca >= 0 and ca == cb and oa != ob and self._arc_edge(edges, a, b, ca, oa, ob):
                c = self.circles[ca]
                pieces.append(Piece(self.points[a], self.points[b], ca, c.start + oa, ob - oa))
            elif self.points[a] != self.points[b]:
                pieces.append(Piece(self.points[a], self.points[b]))
        g = exits[best[1]][1]
        if g != self.points[best[1]]:
            pieces.append(Piece(self.points[best[1]], g))
        return TangentPath(best[0], pieces)

    def _arc_edge(self, edges, a, b, ci, oa, ob) -> bool:
        w = self.margin * abs(ob - oa)
        return any(u == b and abs(x - w) < 1e-12 for u, x in edges[a])

    def distances_to_rect(self, rect: Sequence[float]) -> dict[int, float]:
        """Exact free distance from every static node to the rectangle (for bounds from a set of sources)."""
        edges, exits, _ = self._query_graph([], rect)
        dist: dict[int, float] = {}
        heap = [(d, v) for v, (d, _g) in exits.items()]
        heapq.heapify(heap)
        while heap:
            d, v = heapq.heappop(heap)
            if v in dist:
                continue
            dist[v] = d
            for u, w in edges.get(v, []):
                if u not in dist:
                    heapq.heappush(heap, (d + w, u))
        return dist


def _closest_in_rect(p: Sequence[float], rect: Sequence[float]) -> Point:
    return (min(max(p[0], rect[0]), rect[2]), min(max(p[1], rect[1]), rect[3]))


def polyline(path: TangentPath, margin: float, rel_tol: float = 2e-7) -> list[Point]:
    """The path as a polyline outside every arc (circumscribed pieces), at most `rel_tol` x length longer.

    An arc of angle a drawn with k tangent pieces is 2 m k tan(a / 2k) long, about m a^3 / (12 k^2)
    more than the arc; k is chosen so that the arcs together stay within the tolerance.
    """
    arcs = [p for p in path.pieces if p.circle >= 0]
    budget = rel_tol * max(path.length, 1e-9) / max(len(arcs), 1)
    out: list[Point] = [path.pieces[0].a] if path.pieces else []
    for piece in path.pieces:
        if piece.circle < 0:
            out.append(piece.b)
            continue
        a = abs(piece.sweep)
        r = margin
        k = max(1, math.ceil(math.sqrt(r * a**3 / (12 * budget))))
        half = piece.sweep / (2 * k)
        reach = r / math.cos(half)
        cx = piece.a[0] - margin * math.cos(piece.a0)
        cy = piece.a[1] - margin * math.sin(piece.a0)
        for i in range(k):
            th = piece.a0 + (2 * i + 1) * half
            out.append((cx + reach * math.cos(th), cy + reach * math.sin(th)))
        out.append(piece.b)
    # Drop repeated points.
    clean: list[Point] = []
    for p in out:
        if not clean or math.dist(clean[-1], p) > 1e-12:
            clean.append(p)
    return clean
