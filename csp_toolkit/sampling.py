"""A thin wrapper over OMPL for sampling-based planning of a disk in the plane among polygons."""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator, Sequence
from typing import Any

PLANNERS = ("RRTConnect", "RRTstar", "InformedRRTstar", "BITstar", "PRM", "PRMstar")


@contextlib.contextmanager
def _quiet() -> Iterator[None]:
    # The OMPL wheel logs from C++ straight to file descriptor 1, which would pollute a program's answer.
    sys.stdout.flush()
    saved, devnull = os.dup(1), os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)


def plan(start: Sequence[float], goal: Sequence[float], obstacles: Sequence, bounds: Sequence[float], *,
         radius: float = 0.0, planner: str = "RRTConnect", time_limit_s: float = 1.0, simplify: bool = True,
         resolution: float = 0.002, seed: int | None = 1) -> list[tuple[float, float]] | None:
    """A collision-free polyline for a disk of `radius` from start to goal inside bounds (xmin, ymin, xmax, ymax), or None."""
    if planner not in PLANNERS:
        raise ValueError(f"unknown planner {planner!r}; choose from {', '.join(PLANNERS)}")
    import shapely
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou
    from shapely.ops import unary_union

    from csp_toolkit.geometry import inflate

    ou.setLogLevel(ou.LOG_NONE)
    if seed is not None and hasattr(ou, "RNG") and hasattr(ou.RNG, "setSeed"):
        ou.RNG.setSeed(seed)
    blocked = unary_union([inflate(o, radius) for o in obstacles]) if obstacles else None
    if blocked is not None:
        shapely.prepare(blocked)
    xmin, ymin, xmax, ymax = (float(v) for v in bounds)
    space = ob.RealVectorStateSpace(2)
    box = ob.RealVectorBounds(2)
    box.setLow(0, xmin + radius)
    box.setHigh(0, xmax - radius)
    box.setLow(1, ymin + radius)
    box.setHigh(1, ymax - radius)
    space.setBounds(box)
    si = ob.SpaceInformation(space)

    def valid(state: Any) -> bool:  # an OMPL state: indexable by coordinate
        return blocked is None or not shapely.intersects_xy(blocked, state[0], state[1])

    si.setStateValidityChecker(valid)
    si.setStateValidityCheckingResolution(resolution)
    si.setup()
    problem = ob.ProblemDefinition(si)
    s, g = space.allocState(), space.allocState()
    s[0], s[1] = float(start[0]), float(start[1])
    g[0], g[1] = float(goal[0]), float(goal[1])
    problem.addStartState(s)
    problem.setGoalState(g)
    problem.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    algo = getattr(og, planner)(si)
    algo.setProblemDefinition(problem)
    algo.setup()
    with _quiet():
        status = algo.solve(float(time_limit_s))
    if "Exact" not in str(status):
        return None
    path = problem.getSolutionPath()
    if simplify:
        with _quiet():
            og.PathSimplifier(si).simplifyMax(path)
    return [(float(path.getState(i)[0]), float(path.getState(i)[1])) for i in range(path.getStateCount())]
