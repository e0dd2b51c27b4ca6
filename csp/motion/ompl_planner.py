"""OMPL as a second, sampling-based path planner (RRT*, BIT*, PRM*, ... by name) for the motion tasks;
its paths are checked exactly and scheduled by the same prioritised space-time search."""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator

import shapely
from shapely.ops import unary_union

from csp.geometry import inflate_outer
from csp.motion.prioritised import candidate_orders, chain_roadmap, makespan, plan_prioritised
from csp.motion.problem import PLAN_MARGIN, MotionProblem, RobotSpec, Trajectory
from csp.motion.roadmap import VisibilityPlanner

PLANNERS = ("RRTstar", "BITstar", "PRMstar", "InformedRRTstar", "RRTConnect", "PRM")


@contextlib.contextmanager
def quiet_stdout() -> Iterator[None]:
    """Send file descriptor 1 to /dev/null: the OMPL wheel logs from C++ straight to stdout."""
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)


def ompl_path(problem: MotionProblem, robot: RobotSpec, goal: tuple[float, float], planner: str,
              budget_s: float, seed: int = 1) -> list[tuple[float, float]] | None:
    """An OMPL path from the robot's start to `goal`, or None when OMPL finds none in the budget."""
    if planner not in PLANNERS:
        raise ValueError(f"unknown OMPL planner {planner!r}; choose from {', '.join(PLANNERS)}")
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(seed) if hasattr(ou, "RNG") and hasattr(ou.RNG, "setSeed") else None
    margin = problem.margin(robot) + PLAN_MARGIN
    # Sampled states keep a little extra room so the discrete motion checks cannot clip a corner.
    blocked = unary_union([inflate_outer(p, margin + 0.01) for p in problem.obstacles.values()])
    shapely.prepare(blocked)
    xmin, ymin, xmax, ymax = problem.workspace
    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, xmin + margin)
    bounds.setHigh(0, xmax - margin)
    bounds.setLow(1, ymin + margin)
    bounds.setHigh(1, ymax - margin)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)

    def valid(state) -> bool:
        return not shapely.intersects_xy(blocked, state[0], state[1])

    si.setStateValidityChecker(valid)
    si.setStateValidityCheckingResolution(0.002)
    si.setup()
    pdef = ob.ProblemDefinition(si)
    start = space.allocState()
    start[0], start[1] = robot.start
    target = space.allocState()
    target[0], target[1] = goal
    pdef.addStartState(start)
    pdef.setGoalState(target)
    pdef.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    algo = getattr(og, planner)(si)
    algo.setProblemDefinition(pdef)
    algo.setup()
    with quiet_stdout():
        status = algo.solve(float(budget_s))
    if "Exact" not in str(status):
        return None
    path = pdef.getSolutionPath()
    pts = [(float(path.getState(i)[0]), float(path.getState(i)[1])) for i in range(path.getStateCount())]
    return pts


def plan_ompl(problem: MotionProblem, planner: str, budget_s: float = 1.0) -> dict[str, Trajectory] | None:
    """OMPL paths to the goal points the visibility planner picks, checked exactly, then scheduled."""
    vis = VisibilityPlanner(problem)
    roadmaps = {}
    for robot in problem.robots:
        best = vis.shortest_path(robot)
        if best is None:
            return None
        pts = ompl_path(problem, robot, best[1][-1], planner, budget_s)
        graph = vis.graph(robot)
        if pts is None or not all(graph.visible(a, b) for a, b in zip(pts, pts[1:], strict=False)):
            return None
        roadmaps[robot.name] = chain_roadmap(pts)
    tried = [plan_prioritised(problem, roadmaps, order) for order in candidate_orders(problem, roadmaps)]
    plans = [p for p in tried if p is not None]
    return min(plans, key=makespan) if plans else None
