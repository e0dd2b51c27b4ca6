"""Exact single-robot shortest paths (tangent graph with arcs) for a motion problem, their drawn
polylines, sound length bounds, and prioritised schedules along those paths."""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from csp.geometry.tangent import TangentGraph, TangentPath, polyline
from csp.geometry.timing import time_parameterise
from csp.geometry.trajectory import least_separation_arrays
from csp.motion.prioritised import (
    Roadmap,
    chain_roadmap,
    makespan,
    plan_robot,
    precedence_order,
    simplify,
    visibility_roadmap,
)
from csp.motion.problem import PLAN_MARGIN, MotionProblem, RobotSpec, Trajectory
from csp.motion.roadmap import VisibilityPlanner

# The drawn arcs are at most this much longer (relative to the whole path) than the exact ones.
DRAW_TOL = 2e-7
ALL_ORDERS_UP_TO = 3
DELAY_STEP = 0.01
CHAIN_EXPANSIONS = 300


class ExactPlanner:
    """Tangent graphs per robot radius: exact ones for planning, relaxed ones (validator slack) for bounds."""

    def __init__(self, problem: MotionProblem, geom_tol: float = 1e-6):
        self.problem = problem
        self.geom_tol = geom_tol
        self._graphs: dict[tuple[float, float, bool], TangentGraph] = {}
        self._paths: dict[str, TangentPath | None] = {}
        self.memo: dict[str, Any] = {}  # task-specific values derived from the same geometry (bounds)

    def graph(self, robot: RobotSpec, bound: bool = False) -> TangentGraph:
        """The robot's tangent graph; `bound` shrinks the margin and grows the region by the validator's slack."""
        key = (robot.radius, self.problem.margin(robot), bound)
        if key not in self._graphs:
            x0, y0, x1, y1 = self.problem.workspace
            r = robot.radius
            slack = self.geom_tol if bound else 0.0
            region = (x0 + r - slack, y0 + r - slack, x1 - r + slack, y1 - r + slack)
            self._graphs[key] = TangentGraph(list(self.problem.obstacles.values()), self.problem.margin(robot) - slack,
                                             region, check_arcs=not bound)
        return self._graphs[key]

    def path(self, robot: RobotSpec) -> TangentPath | None:
        """The exact shortest path of the robot's centre into its goal rectangle."""
        if robot.name not in self._paths:
            self._paths[robot.name] = self.graph(robot).shortest_path(robot.start, robot.goal)
        return self._paths[robot.name]

    def reachable_path(self, robot: RobotSpec) -> TangentPath:
        """`path` for a robot that must reach its goal (checked instances); raises ValueError when it cannot."""
        path = self.path(robot)
        if path is None:
            raise ValueError(f"{robot.name} has no path into its goal")
        return path

    def drawn(self, robot: RobotSpec) -> list[tuple[float, float]] | None:
        """The exact path drawn as a polyline outside its arcs."""
        path = self.path(robot)
        return None if path is None else polyline(path, self.problem.margin(robot), DRAW_TOL)

    def length_bound(self, robot: RobotSpec) -> float:
        """A lower bound on any validated path's length: the exact shortest path with the validator's slack."""
        return self.point_bound(robot, robot.goal)

    def point_bound(self, robot: RobotSpec, target: Sequence[float], source: Sequence[float] | None = None) -> float:
        """Lower bound on the free distance from `source` (default the start) into rectangle `target`."""
        g = self.geom_tol
        rect = [target[0] - g, target[1] - g, target[2] + g, target[3] + g]
        path = self.graph(robot, bound=True).shortest_path(source or robot.start, rect)
        return math.inf if path is None else path.length

    def from_rect_bound(self, robot: RobotSpec, source: Sequence[float], target: Sequence[float]) -> float:
        """Lower bound on the free distance from any point of rectangle `source` into rectangle `target`.

        A path leaves the source straight, reaches a circle, and first departs it at a graph node N;
        its length is at least |source - N| (chord <= arc) plus N's distance to the target. A path that
        never touches a circle is at least the straight distance between the two rectangles.
        """
        g = self.geom_tol
        rect = [target[0] - g, target[1] - g, target[2] + g, target[3] + g]
        graph = self.graph(robot, bound=True)
        dist = graph.distances_to_rect(rect)
        terms = [_rect_rect(source, rect)]
        terms += [_rect_point(source, graph.points[v]) + d for v, d in dist.items()]
        return min(terms)


def _rect_point(rect: Sequence[float], p: Sequence[float]) -> float:
    dx = max(rect[0] - p[0], 0.0, p[0] - rect[2])
    dy = max(rect[1] - p[1], 0.0, p[1] - rect[3])
    return math.hypot(dx, dy)


def _rect_rect(a: Sequence[float], b: Sequence[float]) -> float:
    dx = max(b[0] - a[2], 0.0, a[0] - b[2])
    dy = max(b[1] - a[3], 0.0, a[1] - b[3])
    return math.hypot(dx, dy)


def exact_orders(problem: MotionProblem, lengths: dict[str, float], hints: Sequence[Sequence[str]] = ()) -> list[list[str]]:
    """Priority orders to try: every order for a few robots, else the hints and longest/shortest first."""
    names = [r.name for r in problem.robots]
    if len(names) <= ALL_ORDERS_UP_TO:
        orders = [list(o) for o in itertools.permutations(names)]
    else:
        orders = [list(h) for h in hints]
        orders += [sorted(names, key=lambda n: (-lengths[n], n)), sorted(names, key=lambda n: (lengths[n], n))]
    unique: list[list[str]] = []
    for o in orders:
        if o not in unique:
            unique.append(o)
    return unique


def _delayed(timed: Trajectory, others: Sequence[Trajectory], limit: float, t_limit: float) -> Trajectory | None:
    """The timed path started after the least delay (DELAY_STEP steps) keeping `limit` from `others`."""
    duration = timed[-1][2]
    x, y = timed[0][0], timed[0][1]
    # Robots that never come within `limit` of this path's box cannot conflict at any delay.
    xs, ys = [p[0] for p in timed], [p[1] for p in timed]
    box = (min(xs) - limit, min(ys) - limit, max(xs) + limit, max(ys) + limit)
    others = [o for o in others if not (max(p[0] for p in o) < box[0] or min(p[0] for p in o) > box[2]
                                        or max(p[1] for p in o) < box[1] or min(p[1] for p in o) > box[3])]
    arrays = [np.asarray(o, dtype=float) for o in others]
    base = np.asarray(timed, dtype=float)
    head = np.asarray([[x, y, 0.0]])
    k = 0
    while k * DELAY_STEP + duration <= t_limit + 1e-9:
        d = round(k * DELAY_STEP, 6)
        mine = base if d == 0 else np.vstack([head, base + np.asarray([0.0, 0.0, d])])
        for j, other in enumerate(arrays):
            if least_separation_arrays(mine, other) < limit:
                # The robot in the way is likely in the way of the next delay too: check it first.
                arrays.insert(0, arrays.pop(j))
                break
        else:
            return timed if d == 0 else [(x, y, 0.0)] + [(p[0], p[1], p[2] + d) for p in timed]
        k += 1
    return None


def _schedule(problem: MotionProblem, order: Sequence[str], timed: dict[str, Trajectory], roadmaps, fallback,
              t_limit: float, max_expansions: int, search: bool = True) -> dict[str, Trajectory] | None:
    limit = problem.separation + PLAN_MARGIN
    by_name = {r.name: r for r in problem.robots}
    done: dict[str, Trajectory] = {}
    for k, name in enumerate(order):
        others = list(done.values()) + [[(*by_name[n].start, 0.0)] for n in order[k + 1:]]
        traj = _delayed(timed[name], others, limit, t_limit)
        if traj is None and not search:
            return None
        if traj is None:
            traj = plan_robot(roadmaps[name], others, limit, problem.v_max, t_limit, CHAIN_EXPANSIONS)
        if traj is None and fallback is not None:
            traj = plan_robot(fallback()[name], others, limit, problem.v_max, t_limit, max_expansions)
        if traj is None:
            return None
        done[name] = simplify(traj)
    return {r.name: done[r.name] for r in problem.robots}


def plan_exact(problem: MotionProblem, planner: ExactPlanner | None = None, hints: Sequence[Sequence[str]] = (),
               max_expansions: int = 4000, max_orders: int | None = None) -> dict[str, Trajectory] | None:
    """Each robot on its exact shortest path, started after the least delay that keeps clear of the
    robots planned before it (space-time search on the path, then on the visibility roadmap, when no
    delay works); the best makespan over the priority orders tried, each order cut off at the best
    makespan so far."""
    planner = planner or ExactPlanner(problem)
    roadmaps, lengths, timed = {}, {}, {}
    for robot in problem.robots:
        pts = planner.drawn(robot)
        if pts is None:
            return None
        if len(pts) == 1:
            pts = [pts[0], pts[0]]
        roadmaps[robot.name] = chain_roadmap(pts)
        timed[robot.name] = time_parameterise(pts, problem.v_max)
        lengths[robot.name] = planner.reachable_path(robot).length
    cache: dict[str, Roadmap] = {}

    def fallback() -> dict[str, Roadmap]:
        if not cache:
            vis = VisibilityPlanner(problem)
            cache.update({r.name: visibility_roadmap(vis.graph(r), r) for r in problem.robots})
        return cache

    best: dict[str, Trajectory] | None = None
    lower = max(lengths.values()) / problem.v_max
    longest = sorted(lengths, key=lambda n: (-lengths[n], n))
    hints = [*hints, precedence_order(problem, roadmaps, longest)]
    for order in exact_orders(problem, lengths, hints)[:max_orders]:
        cutoff = problem.t_max if best is None else makespan(best) - 1e-6
        # Space-time search only until a first schedule exists; later orders only try start delays.
        plan = _schedule(problem, order, timed, roadmaps, fallback if len(problem.robots) > 1 else None, cutoff,
                         max_expansions, search=best is None)
        if plan is not None and (best is None or makespan(plan) < makespan(best) - 1e-9):
            best = plan
            if makespan(best) <= lower + 1e-9:
                break
    return best
