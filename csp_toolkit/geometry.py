"""Planar geometry for motion planning: polygons, inflation, visibility graphs, paths, timing, conflicts.

Shortest paths run on visibility or tangent graphs; timing parameterises a path at a maximum speed;
conflict checks compare timed paths pairwise, exactly.

Points are (x, y) tuples; a timed path is a list of (x, y, t) waypoints joined by straight segments at
constant speed, resting at the last waypoint. Obstacles are shapely polygons (`polygon(points)`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import networkx as nx
import shapely
from shapely.geometry import LineString, Point, Polygon

Pt = tuple[float, float]
Timed = list[tuple[float, float, float]]
_EPS = 1e-9


def polygon(points: Sequence[Sequence[float]]) -> Polygon:
    """A shapely polygon from its vertices (any orientation)."""
    return Polygon([(float(x), float(y)) for x, y in points])


def inflate(shape: Polygon, radius: float, quad_segs: int = 4) -> Polygon:
    """An outer polygonal approximation of all points within `radius` of `shape` (never smaller than the true set)."""
    if radius <= 0:
        return shape
    # buffer() puts its arc vertices on the circle, so its chords cut inside; enlarging the radius by
    # 1/cos(half the chord angle) makes every chord tangent to the true arc or outside it.
    grow = radius / math.cos(math.pi / (4 * quad_segs))
    return shape.buffer(grow, quad_segs=quad_segs)


def segment_clear(a: Pt, b: Pt, obstacles: Iterable[Polygon]) -> bool:
    """True when the segment a-b does not enter any obstacle's interior (touching edges is allowed)."""
    seg = LineString([a, b]) if a != b else Point(a)
    return not any(seg.relate_pattern(obs, "T********") for obs in obstacles)


def _vertices(obstacles: Sequence[Polygon]) -> list[tuple[Pt, int, int]]:
    out = []
    for k, obs in enumerate(obstacles):
        ring = list(shapely.get_coordinates(obs.exterior))[:-1]
        for i in range(len(ring)):
            out.append(((float(ring[i][0]), float(ring[i][1])), k, i))
    return out


def _side(a: Pt, b: Pt, p: Sequence[float]) -> float:
    return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])


def _tangent_at(v: Pt, other: Pt, obs: Polygon, i: int) -> bool:
    """True when the line through v and `other` supports `obs` at its vertex i (both neighbours on one side)."""
    ring = list(shapely.get_coordinates(obs.exterior))[:-1]
    prev, nxt = ring[i - 1], ring[(i + 1) % len(ring)]
    s1, s2 = _side(other, v, prev), _side(other, v, nxt)
    return s1 * s2 >= -_EPS


def visibility_graph(obstacles: Sequence[Polygon], points: Iterable[Pt] = (), *, tangent_only: bool = False,
                     bounds: tuple[float, float, float, float] | None = None) -> nx.Graph:
    """Graph on obstacle vertices and `points` joining mutually visible pairs, weighted by length; tangent_only keeps bitangents."""
    # Each node is a point and, for an obstacle's vertex, (obstacle index, vertex index).
    nodes: list[tuple[Pt, tuple[int, int] | None]] = [(pt, (k, i)) for pt, k, i in _vertices(obstacles)]
    nodes += [((float(p[0]), float(p[1])), None) for p in points]
    if bounds is not None:
        xmin, ymin, xmax, ymax = bounds
        nodes = [n for n in nodes if xmin - _EPS <= n[0][0] <= xmax + _EPS and ymin - _EPS <= n[0][1] <= ymax + _EPS]
    # A vertex inside another obstacle can never be on a free path.
    nodes = [n for n in nodes if not any(obs.contains(Point(n[0])) for obs in obstacles)]
    graph = nx.Graph()
    for pt, _ in nodes:
        graph.add_node(pt)
    for a in range(len(nodes)):
        for b in range(a + 1, len(nodes)):
            (pa, corner_a), (pb, corner_b) = nodes[a], nodes[b]
            if pa == pb:
                continue
            if tangent_only and (
                    (corner_a is not None and not _tangent_at(pa, pb, obstacles[corner_a[0]], corner_a[1]))
                    or (corner_b is not None and not _tangent_at(pb, pa, obstacles[corner_b[0]], corner_b[1]))):
                continue
            if segment_clear(pa, pb, obstacles):
                graph.add_edge(pa, pb, weight=math.dist(pa, pb))
    return graph


def tangent_graph(obstacles: Sequence[Polygon], points: Iterable[Pt] = (), *,
                  bounds: tuple[float, float, float, float] | None = None) -> nx.Graph:
    """The reduced visibility graph (bitangent edges only): same shortest paths, far fewer edges."""
    return visibility_graph(obstacles, points, tangent_only=True, bounds=bounds)


def shortest_path(obstacles: Sequence[Polygon], start: Pt, goal: Pt, *,
                  bounds: tuple[float, float, float, float] | None = None) -> tuple[list[Pt], float] | None:
    """The shortest obstacle-avoiding polyline from start to goal and its length, or None if there is none."""
    start, goal = (float(start[0]), float(start[1])), (float(goal[0]), float(goal[1]))
    graph = tangent_graph(obstacles, [start, goal], bounds=bounds)
    return graph_shortest_path(graph, start, goal)


def graph_shortest_path(graph: nx.Graph, start: Pt, goal: Pt) -> tuple[list[Pt], float] | None:
    """Dijkstra on a graph with `weight` edges (A* with the straight-line distance): path and length, or None."""
    if start not in graph or goal not in graph:
        return None
    try:
        path = nx.astar_path(graph, start, goal, heuristic=math.dist, weight="weight")
    except nx.NetworkXNoPath:
        return None
    return list(path), path_length(path)


def path_length(path: Sequence[Sequence[float]]) -> float:
    """Sum of the segment lengths of a polyline (x, y) or timed path (x, y, t)."""
    return sum(math.dist(a[:2], b[:2]) for a, b in zip(path, path[1:], strict=False))


def time_parameterise(path: Sequence[Pt], v_max: float, t0: float = 0.0, *, waits: Mapping[int, float] | None = None,
                      digits: int | None = None) -> Timed:
    """Timed waypoints driving `path` at speed v_max from time t0 (waits[i] seconds held at waypoint i)."""
    if v_max <= 0:
        raise ValueError("v_max must be positive")
    timed: Timed = []
    t = float(t0)
    for i, p in enumerate(path):
        if i:
            t += math.dist(path[i - 1], p) / v_max
        timed.append((float(p[0]), float(p[1]), t))
        if waits and waits.get(i):
            t += float(waits[i])
            timed.append((float(p[0]), float(p[1]), t))
    if digits is not None:
        # Rounded times are rounded up, so no segment becomes faster than v_max.
        scale = 10 ** digits
        out: Timed = []
        for x, y, tt in timed:
            up = math.ceil(tt * scale - 1e-9) / scale
            if out and up <= out[-1][2]:
                up = out[-1][2] + 1 / scale
            out.append((x, y, up))
        timed = out
    return timed


def position_at(path: Timed, t: float) -> Pt:
    """Where a timed path is at time t (at its first waypoint before it starts, at its last after it ends)."""
    if t <= path[0][2]:
        return path[0][0], path[0][1]
    for (x0, y0, t0), (x1, y1, t1) in zip(path, path[1:], strict=False):
        if t <= t1:
            f = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
            return x0 + f * (x1 - x0), y0 + f * (y1 - y0)
    return path[-1][0], path[-1][1]


@dataclass(frozen=True)
class Conflict:
    """Two timed paths closer than allowed: their names, the time of closest approach and the distance."""

    a: str
    b: str
    time: float
    distance: float


def closest_approach(p: Timed, q: Timed) -> tuple[float, float]:
    """The least distance between two timed paths over all time, and when it happens (exact, piecewise linear)."""
    times = sorted({w[2] for w in p} | {w[2] for w in q})
    best = (math.dist(position_at(p, times[0]), position_at(q, times[0])), times[0])
    for t0, t1 in zip(times, times[1:], strict=False):
        a0, b0 = position_at(p, t0), position_at(q, t0)
        a1, b1 = position_at(p, t1), position_at(q, t1)
        # On [t0, t1] both move linearly, so their difference d(s) = d0 + s (d1 - d0) is linear in s.
        d0 = (a0[0] - b0[0], a0[1] - b0[1])
        dd = (a1[0] - b1[0] - d0[0], a1[1] - b1[1] - d0[1])
        denom = dd[0] ** 2 + dd[1] ** 2
        s = 0.0 if denom < _EPS else min(1.0, max(0.0, -(d0[0] * dd[0] + d0[1] * dd[1]) / denom))
        dist = math.hypot(d0[0] + s * dd[0], d0[1] + s * dd[1])
        if dist < best[0]:
            best = (dist, t0 + s * (t1 - t0))
    return best


def conflicts(paths: Mapping[str, Timed], separation: float | Mapping[tuple[str, str], float]) -> list[Conflict]:
    """Every pair of timed paths whose centres come closer than `separation` (one number or per pair)."""
    names = sorted(paths)
    found = []
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            need = separation if isinstance(separation, (int, float)) else separation.get((a, b), separation.get((b, a), 0.0))
            dist, when = closest_approach(paths[a], paths[b])
            if dist < need - _EPS:
                found.append(Conflict(a, b, when, dist))
    return found


def path_clear(path: Sequence[Sequence[float]], obstacles: Iterable[Polygon], radius: float = 0.0) -> bool:
    """True when a disk of `radius` swept along the polyline keeps out of every obstacle's interior."""
    line = LineString([(p[0], p[1]) for p in path]) if len(path) > 1 else Point(path[0][0], path[0][1])
    return all(line.distance(obs) >= radius - _EPS and not line.relate_pattern(obs, "T********") for obs in obstacles)
