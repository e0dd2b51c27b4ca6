"""Single-robot shortest paths on the visibility graph of inflated obstacles, and their lower bounds."""

from __future__ import annotations

import math
from functools import cached_property

from csp.geometry import VisibilityGraph
from csp.motion.problem import PLAN_MARGIN, MotionProblem, RobotSpec


class VisibilityPlanner:
    """Shortest paths for each robot of a problem, with graphs cached per inflation margin."""

    def __init__(self, problem: MotionProblem, detours: bool = True):
        self.problem = problem
        self.detours = detours
        self._graphs: dict[tuple[float, bool], VisibilityGraph] = {}

    @cached_property
    def detour_points(self) -> list[tuple[float, float]]:
        """Points around every robot's start and goal where a robot can step aside or wait."""
        if not self.detours:
            return []
        pts: list[tuple[float, float]] = []
        ring = self.problem.separation * 1.05 + PLAN_MARGIN
        for robot in self.problem.robots:
            gx0, gy0, gx1, gy1 = robot.goal
            for cx, cy in (robot.start, ((gx0 + gx1) / 2, (gy0 + gy1) / 2)):
                for k in range(4):
                    a = math.pi * (k / 2 + 0.25)
                    pts.append((cx + ring * math.cos(a), cy + ring * math.sin(a)))
        return pts

    def graph(self, robot: RobotSpec, outer: bool = True) -> VisibilityGraph:
        """The visibility graph for the robot's centre (outer: always safe; inner: a relaxation)."""
        margin = self.problem.margin(robot) + (PLAN_MARGIN if outer else 0.0)
        key = (round(margin, 9), outer)
        if key not in self._graphs:
            obstacles = list(self.problem.obstacles.values())
            extra = self.detour_points if outer else []
            self._graphs[key] = VisibilityGraph(obstacles, margin, self.problem.workspace, outer=outer,
                                                extra_points=extra)
        return self._graphs[key]

    def shortest_path(self, robot: RobotSpec) -> tuple[float, list[tuple[float, float]]] | None:
        """The shortest safe polyline from the robot's start into its goal rectangle, or None."""
        return self.graph(robot).shortest_path_to_rect(robot.start, robot.goal)

    def lower_bound(self, robot: RobotSpec) -> float:
        """A lower bound on the robot's path length (inscribed inflation, walls ignored)."""
        return self.graph(robot, outer=False).lower_bound_to_rect(robot.start, robot.goal)
