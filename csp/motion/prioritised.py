"""Prioritised multi-robot planning in space-time: each robot in turn takes its shortest route after
the least start delay, or else searches a roadmap with waits, avoiding the robots planned before it."""

from __future__ import annotations

import bisect
import heapq
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

from csp.geometry import VisibilityGraph
from csp.motion.problem import PLAN_MARGIN, MotionProblem, RobotSpec, Trajectory

WAITS = (0.1, 0.3, 0.9)
TIME_BIN = 0.02


@dataclass
class Roadmap:
    """Points a robot may travel between in straight lines, where it may stop at the goal, and the
    remaining distance to the goal from each point (the search heuristic)."""

    points: list[tuple[float, float]]
    adj: dict[int, list[tuple[int, float]]]
    start: int
    exits: dict[int, tuple[float, float]]
    to_goal: dict[int, float]


def visibility_roadmap(vg: VisibilityGraph, robot: RobotSpec) -> Roadmap:
    """The visibility graph plus the robot's start, with straight exits into its goal rectangle."""
    points = list(vg.points) + [tuple(robot.start)]
    start = len(points) - 1
    adj: dict[int, list[tuple[int, float]]] = {i: [] for i in range(len(points))}
    for i, j, d in vg.graph.edges(data="weight"):
        adj[i].append((j, d))
        adj[j].append((i, d))
    for j in vg.neighbours_of_point(robot.start):
        d = math.dist(robot.start, points[j])
        adj[start].append((j, d))
        adj[j].append((start, d))
    exits: dict[int, tuple[float, float]] = {}
    for i, g in enumerate(vg.rect_exits(points, robot.goal)):
        if g is not None:
            exits[i] = g
    return _with_heuristic(points, adj, start, exits)


def chain_roadmap(path: Sequence[Sequence[float]]) -> Roadmap:
    """A roadmap that only follows one polyline (used to schedule paths found by other planners)."""
    points = [(float(x), float(y)) for x, y in path]
    adj: dict[int, list[tuple[int, float]]] = {i: [] for i in range(len(points))}
    for i in range(len(points) - 1):
        adj[i].append((i + 1, math.dist(points[i], points[i + 1])))
    return _with_heuristic(points, adj, 0, {len(points) - 1: points[-1]})


def _with_heuristic(points, adj, start, exits) -> Roadmap:
    # One Dijkstra from the goal over reversed edges (exits are the sources) gives every distance.
    back: dict[int, list[tuple[int, float]]] = {i: [] for i in adj}
    for i, nbrs in adj.items():
        for j, w in nbrs:
            back[j].append((i, w))
    dist: dict[int, float] = {}
    heap = [(math.dist(points[i], e), i) for i, e in exits.items()]
    heapq.heapify(heap)
    while heap:
        d, i = heapq.heappop(heap)
        if i in dist:
            continue
        dist[i] = d
        for j, w in back[i]:
            if j not in dist:
                heapq.heappush(heap, (d + w, j))
    return Roadmap(points, adj, start, exits, dist)


class _Obstacle:
    """Another robot's trajectory, for fast exact separation checks (plain floats: the arrays are tiny)."""

    def __init__(self, traj: Trajectory):
        self.t = [float(w[2]) for w in traj]
        self.x = [float(w[0]) for w in traj]
        self.y = [float(w[1]) for w in traj]
        self.box = (min(self.x), min(self.y), max(self.x), max(self.y))

    def at(self, t: float) -> tuple[float, float]:
        ts = self.t
        if t <= ts[0]:
            return self.x[0], self.y[0]
        if t >= ts[-1]:
            return self.x[-1], self.y[-1]
        k = bisect.bisect_right(ts, t) - 1
        s = (t - ts[k]) / (ts[k + 1] - ts[k])
        return self.x[k] + s * (self.x[k + 1] - self.x[k]), self.y[k] + s * (self.y[k + 1] - self.y[k])

    def clear_route(self, route: Sequence[Sequence[float]], limit: float) -> bool:
        """Whether a resting robot here is clear of every segment of a route, whenever it is driven."""
        x, y = self.x[0], self.y[0]
        for a, b in zip(route, route[1:], strict=False):
            dx, dy = b[0] - a[0], b[1] - a[1]
            vv = dx * dx + dy * dy
            u = 0.0 if vv == 0 else min(1.0, max(0.0, ((x - a[0]) * dx + (y - a[1]) * dy) / vv))
            if math.hypot(a[0] + u * dx - x, a[1] + u * dy - y) < limit:
                return False
        return True

    def clear(self, p, q, t0: float, t1: float, limit: float) -> bool:
        """Whether a point moving p -> q over [t0, t1] keeps at least `limit` from this trajectory."""
        bx0, by0, bx1, by1 = self.box
        # Far from everywhere this robot ever goes: clear whatever the timing.
        if (min(p[0], q[0]) >= bx1 + limit or max(p[0], q[0]) <= bx0 - limit
                or min(p[1], q[1]) >= by1 + limit or max(p[1], q[1]) <= by0 - limit):
            return True
        if math.isinf(t1):
            t1 = max(t0, self.t[-1])
            q = p
        ts = self.t
        lo, hi = bisect.bisect_right(ts, t0), bisect.bisect_left(ts, t1)
        times = [t0] + ts[lo:hi] + [t1]
        # At its own waypoint times this robot is exactly at its waypoints (what `at` would return).
        where = [self.at(t0)] + list(zip(self.x[lo:hi], self.y[lo:hi], strict=True)) + [self.at(t1)]
        span = t1 - t0
        lim2 = limit * limit
        prev = None
        for t, (bx, by) in zip(times, where, strict=True):
            s = (t - t0) / span if span > 0 else 0.0
            cur = (p[0] + s * (q[0] - p[0]) - bx, p[1] + s * (q[1] - p[1]) - by)
            if cur[0] * cur[0] + cur[1] * cur[1] < lim2:
                return False
            if prev is not None:
                vx, vy = cur[0] - prev[0], cur[1] - prev[1]
                vv = vx * vx + vy * vy
                if vv > 0:
                    u = -(prev[0] * vx + prev[1] * vy) / vv
                    if 0.0 < u < 1.0:
                        dx, dy = prev[0] + u * vx, prev[1] + u * vy
                        if dx * dx + dy * dy < lim2:
                            return False
            prev = cur
        return True


DELAY_STEP = 0.05


def _greedy_route(roadmap: Roadmap) -> list[tuple[float, float]] | None:
    # Follow the distance-to-goal field downhill: the roadmap's shortest route to the goal.
    h, pts = roadmap.to_goal, roadmap.points
    node, route = roadmap.start, [roadmap.points[roadmap.start]]
    for _ in range(len(pts)):
        if node in roadmap.exits and abs(math.dist(pts[node], roadmap.exits[node]) - h[node]) < 1e-9:
            if roadmap.exits[node] != pts[node]:
                route.append(roadmap.exits[node])
            return route
        options = [(w + h[j], j) for j, w in roadmap.adj[node] if j in h]
        if not options:
            return None
        node = min(options)[1]
        route.append(pts[node])
    return None


def plan_delayed(roadmap: Roadmap, others: Sequence[Trajectory], limit: float, v_max: float,
                 t_limit: float) -> Trajectory | None:
    """The shortest route, started after the least delay (in DELAY_STEP steps) that avoids `others`."""
    route = _greedy_route(roadmap)
    if route is None:
        return None
    obstacles = [_Obstacle(o) for o in others]
    lengths = [math.dist(a, b) for a, b in zip(route, route[1:], strict=False)]
    duration = sum(lengths) / v_max
    delay = 0.0
    while delay + duration <= t_limit + 1e-9:
        t = delay
        traj: Trajectory = [(route[0][0], route[0][1], 0.0)]
        ok = delay == 0.0 or all(o.clear(route[0], route[0], 0.0, delay, limit) for o in obstacles)
        if delay > 0:
            traj.append((route[0][0], route[0][1], delay))
        for k, d in enumerate(lengths):
            if not ok:
                break
            t1 = t + d / v_max
            ok = all(o.clear(route[k], route[k + 1], t, t1, limit) for o in obstacles)
            traj.append((route[k + 1][0], route[k + 1][1], t1))
            t = t1
        if ok and all(o.clear(route[-1], route[-1], t, math.inf, limit) for o in obstacles):
            return traj
        delay = round(delay + DELAY_STEP, 6)
    return None


def plan_robot(roadmap: Roadmap, others: Sequence[Trajectory], limit: float, v_max: float, t_limit: float,
               max_expansions: int = 20000) -> Trajectory | None:
    """Earliest-arrival search over (roadmap point, time) with waits, avoiding `others`; None if none found."""
    obstacles = [_Obstacle(o) for o in others]

    def clear(p, q, t0, t1) -> bool:
        return all(o.clear(p, q, t0, t1, limit) for o in obstacles)

    pts = roadmap.points
    h = roadmap.to_goal
    if roadmap.start not in h:
        return None
    counter = itertools.count()
    # Entries: (f, tie, t, node, parent index); finished entries carry node -1 and the goal point.
    heap: list[tuple[float, int, float, int, int]] = [(h[roadmap.start] / v_max, next(counter), 0.0, roadmap.start, -1)]
    records: list[tuple[tuple[float, float], float, int, int]] = []
    seen: set[tuple[int, int]] = set()
    while heap and len(records) < max_expansions:
        f, _tie, t, node, parent = heapq.heappop(heap)
        if node < 0:
            goal = roadmap.exits[records[parent][3]]
            return _unwind(records, parent) + [(goal[0], goal[1], t)]
        key = (node, int(t / TIME_BIN))
        if key in seen:
            continue
        seen.add(key)
        records.append((pts[node], t, parent, node))
        me = len(records) - 1
        p = pts[node]
        if node in roadmap.exits:
            g = roadmap.exits[node]
            ta = t + math.dist(p, g) / v_max
            if ta <= t_limit and clear(p, g, t, ta) and clear(g, g, ta, math.inf):
                heapq.heappush(heap, (ta, next(counter), ta, -1, me))
        for nbr, d in roadmap.adj[node]:
            if nbr not in h:
                continue
            tn = t + d / v_max
            if tn + h[nbr] / v_max > t_limit + 1e-9 or (nbr, int(tn / TIME_BIN)) in seen:
                continue
            if clear(p, pts[nbr], t, tn):
                heapq.heappush(heap, (tn + h[nbr] / v_max, next(counter), tn, nbr, me))
        for w in WAITS:
            tw = t + w
            if tw + h[node] / v_max <= t_limit + 1e-9 and clear(p, p, t, tw):
                heapq.heappush(heap, (tw + h[node] / v_max, next(counter), tw, node, me))
    return None


def _unwind(records, index: int) -> Trajectory:
    out: Trajectory = []
    while index >= 0:
        p, t, parent, _node = records[index]
        out.append((p[0], p[1], t))
        index = parent
    return out[::-1]


def simplify(traj: Trajectory) -> Trajectory:
    """Drop waypoints that neither move nor end a wait (repeated positions inside one wait)."""
    out: Trajectory = [traj[0]]
    for k in range(1, len(traj)):
        w = traj[k]
        if w[2] <= out[-1][2]:
            continue
        if len(out) >= 2 and out[-1][:2] == out[-2][:2] == w[:2]:
            out[-1] = w
        else:
            out.append(w)
    return out


def plan_prioritised(problem: MotionProblem, roadmaps: dict[str, Roadmap], order: Sequence[str],
                     max_expansions: int = 20000, fallback: dict[str, Roadmap] | None = None,
                     chain_expansions: int | None = None) -> dict[str, Trajectory] | None:
    """Plan robots one by one in `order`; later robots wait or detour around earlier ones.

    Robots not yet planned rest at their starts, so earlier robots avoid those starts too. With
    `fallback` roadmaps, a robot whose own roadmap (searched with at most `chain_expansions`) gives
    no schedule searches its fallback roadmap instead.
    """
    limit = problem.separation + PLAN_MARGIN
    by_name = {r.name: r for r in problem.robots}
    done: dict[str, Trajectory] = {}
    for k, name in enumerate(order):
        waiting = [[(*by_name[n].start, 0.0)] for n in order[k + 1:]]
        others = list(done.values()) + waiting
        # Waiting at the start is usually enough (drones queue at the hole); search only otherwise.
        traj = plan_delayed(roadmaps[name], others, limit, problem.v_max, problem.t_max)
        if traj is None:
            traj = plan_robot(roadmaps[name], others, limit, problem.v_max, problem.t_max,
                              chain_expansions or max_expansions)
        if traj is None and fallback is not None:
            traj = plan_robot(fallback[name], others, limit, problem.v_max, problem.t_max, max_expansions)
        if traj is None:
            return None
        done[name] = simplify(traj)
    return {r.name: done[r.name] for r in problem.robots}


def makespan(plan: dict[str, Trajectory]) -> float:
    return max(traj[-1][2] for traj in plan.values())


def _passes_near(route: list[tuple[float, float]] | None, point: Sequence[float], limit: float) -> bool:
    return route is not None and not _Obstacle([(point[0], point[1], 0.0)]).clear_route(route, limit)


def precedence_order(problem: MotionProblem, roadmaps: dict[str, Roadmap], rank: Sequence[str]) -> list[str]:
    """An order in which no robot's shortest route runs through a start not yet left or a goal
    already taken, as far as possible; ties and cycles follow `rank`."""
    limit = problem.separation + PLAN_MARGIN
    routes = {n: _greedy_route(roadmaps[n]) for n in rank}
    by_name = {r.name: r for r in problem.robots}
    goal_point = {n: _route_end(routes[n], by_name[n]) for n in rank}
    before: dict[str, set[str]] = {n: set() for n in rank}  # before[a]: robots that must precede a
    for a in rank:
        for b in rank:
            if a == b:
                continue
            if _passes_near(routes[a], by_name[b].start, limit):
                before[a].add(b)  # b must leave its start before a passes it
            if _passes_near(routes[a], goal_point[b], limit):
                before[b].add(a)  # a must pass before b parks on its goal
    order: list[str] = []
    left = list(rank)
    while left:
        pick = min(left, key=lambda n: (len(before[n] - set(order)), left.index(n)))
        order.append(pick)
        left.remove(pick)
    return order


def _route_end(route, robot: RobotSpec) -> tuple[float, float]:
    return route[-1] if route else robot.start


def candidate_orders(problem: MotionProblem, roadmaps: dict[str, Roadmap]) -> list[list[str]]:
    """Priority orders worth trying: the precedence order of the shortest routes, then longest path first."""
    names = [r.name for r in problem.robots]
    length = {n: roadmaps[n].to_goal.get(roadmaps[n].start, math.inf) for n in names}
    longest = sorted(names, key=lambda n: (-length[n], n))
    orders = [precedence_order(problem, roadmaps, longest), longest]
    unique: list[list[str]] = []
    for o in orders:
        if o not in unique:
            unique.append(o)
    return unique
