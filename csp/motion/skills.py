"""The motion tasks' skill library for step-wise methods, computed from the instance's geometry alone.

Each robot's skills, from its last waypoint:
- `wait`: hold its place for WAIT_STEP seconds;
- moves in a straight line at full speed to
  - its goal region: the goal rectangle's centre and the rectangle's point nearest to the robot;
  - obstacle corners: at every vertex of every obstacle, the point where the two edges' lines,
    pushed outwards by radius + clearance + SLACK, meet (the mitre of the offset polygon); where
    that point lies farther than MITRE_LIMIT offsets from the vertex (a sharp corner), the two
    points pushed out along each edge's normal instead;
  - a fixed lattice: LATTICE[0] x LATTICE[1] points at the centres of equal cells of the workspace.
Points whose disk would leave the workspace or come within radius + clearance of an obstacle are
never offered. A skill is offered in a state when the task's own rules allow it there: the move's
segment keeps the disk inside the workspace and clear of every obstacle, it ends by t_max, and it
keeps `separation` from the other robots' trajectories so far (they rest at their last waypoint).
Nothing here searches for a path, reads a reference or calls a planner: which skill leads to the
goal is the method's choice.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import shapely
from pydantic import BaseModel, ConfigDict

from csp.geometry import closest_point_in_rect, disk_in_workspace, first_separation_violation

WAIT_STEP = 0.5  # seconds a `wait` holds the robot
SLACK = 0.05  # metres kept beyond radius + clearance at corner points
MITRE_LIMIT = 2.0  # longest mitre, in offsets, before a corner gets two edge-normal points instead
LATTICE = (5, 3)  # lattice points along x and y
TOL = 1e-6  # the validator's geometric slack, kept on the safe side here

XY = tuple[float, float]


class Skill(BaseModel):
    """One skill of one robot: `wait`, or `move` to a point."""

    model_config = ConfigDict(frozen=True)

    kind: str  # "wait" | "move"
    to: XY | None = None
    source: str = ""  # goal | corner | lattice (why the point is in the library)


def corner_points(polygon: list[list[float]], offset: float) -> list[XY]:
    """The offset points at every vertex of a convex counter-clockwise polygon (see the module docstring)."""
    pts = [(float(x), float(y)) for x, y in polygon]
    out: list[XY] = []
    k = len(pts)
    for i, (vx, vy) in enumerate(pts):
        normals = []
        for a, b in ((pts[i - 1], pts[i]), (pts[i], pts[(i + 1) % k])):
            ex, ey = b[0] - a[0], b[1] - a[1]
            length = math.hypot(ex, ey) or 1.0
            normals.append((ey / length, -ex / length))  # outward for a counter-clockwise polygon
        (ax, ay), (bx, by) = normals
        cos = ax * bx + ay * by
        mitre = offset * math.sqrt(2 / (1 + cos)) if cos > -1 + 1e-9 else math.inf
        if mitre <= MITRE_LIMIT * offset:
            scale = offset / (1 + cos)
            out.append((vx + scale * (ax + bx), vy + scale * (ay + by)))
        else:
            out += [(vx + offset * ax, vy + offset * ay), (vx + offset * bx, vy + offset * by)]
    return out


def lattice_points(workspace: list[float]) -> list[XY]:
    """The centres of LATTICE equal cells of the workspace."""
    x0, y0, x1, y1 = workspace
    nx, ny = LATTICE
    return [(x0 + (i + 0.5) * (x1 - x0) / nx, y0 + (j + 0.5) * (y1 - y0) / ny) for j in range(ny) for i in range(nx)]


def _oriented(polygon: list[list[float]]) -> list[list[float]]:
    """The polygon counter-clockwise (the prompt says it is; a clockwise one is read reversed)."""
    return polygon if shapely.Polygon(polygon).exterior.is_ccw else polygon[::-1]


@lru_cache(maxsize=256)
def _static_points(workspace: tuple[float, ...], obstacles: tuple[tuple[tuple[float, float], ...], ...],
                   radius: float, clearance: float) -> tuple[tuple[XY, str], ...]:
    """A robot's fixed library points (corners, lattice) that lie in free space."""
    offset = radius + clearance + SLACK
    polys = [shapely.Polygon(p) for p in obstacles]
    found: list[tuple[XY, str]] = []
    for poly in obstacles:
        found += [(p, "corner") for p in corner_points(_oriented([list(v) for v in poly]), offset)]
    found += [(p, "lattice") for p in lattice_points(list(workspace))]
    kept = []
    for p, source in found:
        if not disk_in_workspace(p, p, radius, workspace, tol=-TOL):
            continue
        if polys and float(np.min(shapely.distance(shapely.Point(p), polys))) < radius + clearance + TOL:
            continue
        kept.append(((round(p[0], 4), round(p[1], 4)), source))
    return tuple(dict.fromkeys(kept))


Obstacles = tuple[tuple[tuple[float, float], ...], ...]


def _obstacles(instance) -> Obstacles:
    """The instance's obstacles as hashable vertex tuples (the key of the caches below)."""
    return tuple(tuple((float(x), float(y)) for x, y in poly) for poly in instance.obstacles.values())


@lru_cache(maxsize=256)
def _polygons(obstacles: Obstacles) -> np.ndarray:
    """The obstacles as shapely polygons, built once per scene rather than at every check."""
    return np.asarray([shapely.Polygon(p) for p in obstacles], dtype=object)


def obstacle_polygons(instance) -> np.ndarray:
    """The instance's obstacles as shapely polygons, in the instance's order (built once per scene)."""
    return _polygons(_obstacles(instance))


def library(instance, robot: str, here: XY) -> list[Skill]:
    """Every skill of `robot` standing at `here`, before the state's rules are applied."""
    spec = instance.robots[robot]
    return list(_library(tuple(instance.workspace), _obstacles(instance), spec.radius, instance.clearance,
                         tuple(spec.goal), here))


@lru_cache(maxsize=4096)
def _library(workspace: tuple[float, ...], obstacles: Obstacles, radius: float, clearance: float,
             goal_rect: tuple[float, ...], here: XY) -> tuple[Skill, ...]:
    static = _static_points(workspace, obstacles, radius, clearance)
    gx0, gy0, gx1, gy1 = goal_rect
    goal = [((gx0 + gx1) / 2, (gy0 + gy1) / 2), tuple(closest_point_in_rect(here, list(goal_rect)))]
    skills = [Skill(kind="wait")]
    seen = {(round(here[0], 4), round(here[1], 4))}
    for p, source in [*((g, "goal") for g in goal), *static]:
        q = (round(float(p[0]), 4), round(float(p[1]), 4))
        if q not in seen:
            seen.add(q)
            skills.append(Skill(kind="move", to=q, source=source))
    return tuple(skills)


@lru_cache(maxsize=8192)
def _static_moves(workspace: tuple[float, ...], obstacles: Obstacles, radius: float, clearance: float,
                  goal_rect: tuple[float, ...], here: XY) -> tuple[tuple[Skill, bool], ...]:
    """Each skill from `here` with whether its segment keeps the disk in the workspace and clear of
    every obstacle: the rules that hold whatever the other robots do, decided once per point."""
    skills = _library(workspace, obstacles, radius, clearance, goal_rect, here)
    inside = [s.to is None or disk_in_workspace(here, s.to, radius, list(workspace), tol=-TOL) for s in skills]
    clear = [True] * len(skills)
    moves = [i for i, s in enumerate(skills) if s.kind == "move" and inside[i]]
    if obstacles and moves:
        segs = np.asarray([shapely.LineString([here, skills[i].to]) for i in moves], dtype=object)
        # One vectorised distance matrix (segments x obstacles) instead of a polygon build per check.
        near = shapely.distance(segs[:, None], _polygons(obstacles)[None, :]).min(axis=1)
        for i, d in zip(moves, near, strict=True):
            clear[i] = float(d) >= radius + clearance + TOL
    return tuple((s, inside[i] and clear[i]) for i, s in enumerate(skills))


def _waypoint(instance, last: tuple[float, float, float], skill: Skill) -> tuple[float, float, float]:
    """Where and when the skill ends, from the robot's last waypoint."""
    if skill.kind == "wait":
        return (last[0], last[1], last[2] + WAIT_STEP)
    assert skill.to is not None  # a move skill always names its point
    x, y = skill.to
    return (x, y, last[2] + max(math.dist((x, y), last[:2]) / instance.v_max, 1e-6))


def _timely(instance, state: dict, robot: str, wp: tuple[float, float, float]) -> bool:
    """The rules that depend on the state: the waypoint is reached by t_max and the move keeps
    `separation` from the other robots' trajectories so far."""
    if wp[2] > instance.t_max + TOL:
        return False
    mine = [*state[robot], wp]
    last_t = state[robot][-1][2]
    return all(other == robot or first_separation_violation(mine, traj, instance.separation + TOL,
                                                             t_from=last_t) is None
               for other, traj in state.items())


def allowed(instance, state: dict, robot: str, skill: Skill) -> tuple[float, float, float] | None:
    """The waypoint the skill appends when the task's rules allow it in `state`, else None."""
    spec = instance.robots[robot]
    last = state[robot][-1]
    static = dict(_static_moves(tuple(instance.workspace), _obstacles(instance), spec.radius, instance.clearance,
                                tuple(spec.goal), (last[0], last[1])))
    wp = _waypoint(instance, last, skill)
    if skill.kind == "move":
        ok = static.get(skill)
        if not (ok if ok is not None else _statically_allowed(instance, robot, last, skill)):
            return None
    return wp if _timely(instance, state, robot, wp) else None


def _statically_allowed(instance, robot: str, last: tuple[float, float, float], skill: Skill) -> bool:
    """The static rules for a move outside the robot's library at `last` (checked directly)."""
    spec = instance.robots[robot]
    assert skill.to is not None
    if not disk_in_workspace(last[:2], skill.to, spec.radius, instance.workspace, tol=-TOL):
        return False
    if not instance.obstacles:
        return True
    seg = shapely.LineString([last[:2], skill.to])
    near = float(np.min(shapely.distance(seg, obstacle_polygons(instance))))
    return near >= spec.radius + instance.clearance + TOL


def offered(instance, state: dict) -> list[tuple[str, Skill]]:
    """Every (robot, skill) the rules allow in `state`, robots in the instance's order."""
    out = []
    workspace, obstacles = tuple(instance.workspace), _obstacles(instance)
    for robot, spec in instance.robots.items():
        last = state[robot][-1]
        for skill, static_ok in _static_moves(workspace, obstacles, spec.radius, instance.clearance,
                                              tuple(spec.goal), (last[0], last[1])):
            if static_ok and _timely(instance, state, robot, _waypoint(instance, last, skill)):
                out.append((robot, skill))
    return out
