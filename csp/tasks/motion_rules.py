"""The rules of the continuous motion tasks (Path-Racecars, Path-Drones): the instance and plan models,
the answer's reading and writing, and the exact validator.

Answer: a JSON object robot -> list of `[x, y, t]` waypoints; motion between waypoints is linear
and a robot rests at its last waypoint afterwards.

Validator codes, checked in this order (the first violation is reported; `step` is the 0-based
waypoint or segment index of the offending robot):
- `unknown_robot`: the answer names a robot the instance does not have.
- `missing_robot`: a robot of the instance has no trajectory.
- `empty_trajectory`: a robot's trajectory has no waypoints.
- `late_start`: a robot's first waypoint time is not 0 (within 1e-6 s).
- `time_not_increasing`: waypoint times do not strictly increase.
- `start_mismatch`: the first waypoint is more than 1 cm from the robot's start.
- `goal_missed`: the last waypoint lies outside the robot's goal rectangle (1e-6 m slack).
- `time_limit`: the last waypoint time exceeds t_max (1e-6 s slack).
- `speed_limit`: a segment is faster than v_max (0.1 % slack, for rounded decimals).
- `out_of_workspace`: the robot's disk leaves the workspace on a segment.
- `obstacle_collision`: the disk comes closer than `clearance` to an obstacle on a segment
  (exact swept-disk distance, 1e-6 m slack); the earliest such contact over all robots is named.
- `robot_collision`: two centres come closer than `separation` (exact on the merged waypoint
  times, 1e-6 m slack); the earliest such moment is named.
Parse failures arrive as `malformed` (no JSON object, wrong types, non-finite numbers) or
`duplicate_robot` (a robot named twice).

Cost: the makespan of the plan clamped to the validated limits (`clamped_makespan`), so the slack
above never lowers it below a bound; the stated last time is reported as `makespan`. Robot names
are read canonically (`canonical_robot`).

Scorings: nothing was published for these tasks (no checker, no data), so there are no
published leniencies to reproduce and `paper` judges exactly like `strict`.
"""

from __future__ import annotations

import json
import math
import re
import unicodedata
from collections.abc import Collection, Mapping, Sequence
from typing import Any

import numpy as np
import shapely
from pydantic import BaseModel, ConfigDict, Field

from csp.geometry import first_contact, first_separation_violation, segment_index_at
from csp.geometry.trajectory import Waypoint, least_separation
from csp.geometry.visibility import rect_distance
from csp.motion import skills as _motion_skills
from csp.motion.problem import MotionProblem, RobotSpec
from csp.tasks.models import Instance, ParseError, Plan, Scoring, Verdict
from csp.tasks.parsing import DuplicateKey, first_json_value

START_TOL = 0.01
TIME_TOL = 1e-6
SPEED_TOL = 1e-3
GEOM_TOL = 1e-6


class MotionRobot(BaseModel):
    """A disk robot: start centre, goal rectangle for its final centre, radius."""

    model_config = ConfigDict(extra="forbid")

    start: list[float] = Field(min_length=2, max_length=2)
    goal: list[float] = Field(min_length=4, max_length=4, description="[xmin, ymin, xmax, ymax]")
    radius: float = Field(gt=0)


class MotionInstance(Instance):
    """A workspace with convex obstacles and disk robots that must reach their goal rectangles."""

    workspace: list[float] = Field(min_length=4, max_length=4)
    v_max: float = Field(gt=0)
    t_max: float = Field(gt=0)
    robots: dict[str, MotionRobot]
    obstacles: dict[str, list[list[float]]]
    clearance: float = Field(ge=0)
    separation: float = Field(ge=0)


class MotionPlan(Plan):
    """Timed waypoints per robot."""

    trajectories: dict[str, list[tuple[float, float, float]]]


def motion_problem(instance: MotionInstance) -> MotionProblem:
    """The planner-side view of an instance."""
    robots = [RobotSpec(n, (r.start[0], r.start[1]), _rect(r.goal), r.radius) for n, r in instance.robots.items()]
    obstacles = {n: [(v[0], v[1]) for v in poly] for n, poly in instance.obstacles.items()}
    return MotionProblem(_rect(instance.workspace), obstacles, robots, instance.v_max, instance.t_max,
                         instance.clearance, instance.separation)


# -- parsing ---------------------------------------------------------------------------------------
def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{value!r} is not a finite number")
    return float(value)


def _waypoint(value: Any) -> tuple[float, float, float]:
    if isinstance(value, dict) and {"x", "y", "t"} <= set(value):
        value = [value["x"], value["y"], value["t"]]
    if not isinstance(value, list | tuple) or len(value) != 3:
        raise ValueError(f"waypoint {value!r} is not [x, y, t]")
    x, y, t = (_number(v) for v in value)
    return (x, y, t)


_NAME = re.compile(r"([a-z]+)[ _-]?0*([0-9]+)")


def canonical_robot(name: Any) -> str:
    """The one reading of a robot name: Unicode NFKC (full-width letters and digits become ASCII),
    surrounding spaces dropped, case folded, and `word`, `word number` with `_`, `-`, a space or
    nothing between them and leading zeros dropped: ` Car-01 `, `CAR1` and `car_１` all read `car_1`.
    Any other name is kept as written (and is then an unknown robot)."""
    text = unicodedata.normalize("NFKC", str(name)).strip()
    match = _NAME.fullmatch(text.casefold())
    return f"{match.group(1)}_{int(match.group(2))}" if match else text


def parse_motion(text: str) -> MotionPlan | ParseError:
    """Read robot -> [[x, y, t], ...] from answer text (the first JSON object; names read by
    `canonical_robot`, numbers only as JSON numbers); never raises."""
    try:
        data = first_json_value(text, reject_duplicate_keys=True, accept=lambda v: isinstance(v, dict))
    except DuplicateKey as exc:
        return ParseError(code="duplicate_robot", message=f"robot {exc} is named twice in the answer")
    except (ValueError, RecursionError) as exc:
        return ParseError(message=f"no JSON object of trajectories found: {exc}")
    if not isinstance(data, dict):
        return ParseError(message="the answer must be a JSON object mapping each robot to its waypoints")
    trajectories: dict[str, list[tuple[float, float, float]]] = {}
    for written, value in data.items():
        name = canonical_robot(written)
        if name in trajectories:
            return ParseError(code="duplicate_robot", message=f"robot {name} is named twice in the answer "
                              f"(as {written!r} too)")
        if not isinstance(value, list):
            return ParseError(message=f"the trajectory of {name} must be a list of [x, y, t] waypoints")
        try:
            trajectories[str(name)] = [_waypoint(w) for w in value]
        except ValueError as exc:
            return ParseError(message=f"robot {name}: {exc}")
    return MotionPlan(trajectories=trajectories)


def format_trajectories(trajectories: Mapping[str, Sequence[Sequence[float]]], digits: int = 4) -> str:
    """Answer text: one robot per line, numbers rounded to `digits` decimals."""
    lines = []
    for name, traj in trajectories.items():
        wps = ", ".join("[" + ", ".join(_fmt(v, digits) for v in w) + "]" for w in traj)
        lines.append(f"  {json.dumps(name)}: [{wps}]")
    return "{\n" + ",\n".join(lines) + "\n}"


def _fmt(v: float, digits: int) -> str:
    text = f"{v:.{digits}f}".rstrip("0").rstrip(".")
    return "0" if text in {"-0", ""} else text


# -- validation ------------------------------------------------------------------------------------
def validate_motion(instance: MotionInstance, plan: MotionPlan, scoring: Scoring = Scoring.STRICT) -> Verdict:
    """Judge a plan exactly (no sampling); `paper` is the same as `strict` for these tasks."""
    # Answer names arrive canonical; the instance's names are read the same way to match them.
    spelled = {canonical_robot(n): n for n in instance.robots}
    trajs = {spelled.get(canonical_robot(k), k): v for k, v in plan.trajectories.items()}
    if len(trajs) < len(plan.trajectories):
        return Verdict.fail("duplicate_robot", "two trajectories name the same robot")
    for name in trajs:
        if name not in instance.robots:
            return Verdict.fail("unknown_robot", f"the answer names {name!r}, which is not a robot of this instance")
    for name in instance.robots:
        if name not in trajs:
            return Verdict.fail("missing_robot", f"{name} has no trajectory in the answer", robot=name)
    for name in instance.robots:
        if not trajs[name]:
            return Verdict.fail("empty_trajectory", f"{name} has an empty trajectory", step=0, robot=name)
    checks = (_check_late_start, _check_increasing, _check_start, _check_goal, _check_time_limit, _check_speed,
              _check_workspace)
    for check in checks:
        for name, robot in instance.robots.items():
            verdict = check(instance, name, robot, trajs[name])
            if verdict is not None:
                return verdict
    for verdict in (_check_obstacles(instance, trajs), _check_separation(instance, trajs)):
        if verdict is not None:
            return verdict
    stated = max(traj[-1][2] for traj in trajs.values())
    length = sum(math.dist(a[:2], b[:2]) for traj in trajs.values() for a, b in zip(traj, traj[1:], strict=False))
    return Verdict.ok(cost=clamped_makespan(instance, trajs), makespan=stated, path_length=length)


def clamped_makespan(instance: MotionInstance, trajs) -> float:
    """The cost: the makespan of the plan clamped to the validated limits (issue rule "no plan beats
    a proven bound"). Each robot drives from its exact start to its first waypoint, and no waypoint
    is reached earlier than its stated time or sooner than v_max allows after the previous one; so
    the slack of `late_start`, `start_mismatch` and `speed_limit` can never shorten the cost."""
    worst = 0.0
    for name, traj in trajs.items():
        start = instance.robots[name].start
        t = max(traj[0][2], math.dist(traj[0][:2], start) / instance.v_max)
        for a, b in zip(traj, traj[1:], strict=False):
            t = max(b[2], t + math.dist(a[:2], b[:2]) / instance.v_max)
        worst = max(worst, t)
    return worst


def _check_late_start(instance, name, robot, traj) -> Verdict | None:
    if abs(traj[0][2]) > TIME_TOL:
        return Verdict.fail("late_start", f"{name}'s first waypoint is at t={traj[0][2]:g} s; it must be at t=0", step=0,
                            robot=name, time=traj[0][2])
    return None


def _check_increasing(instance, name, robot, traj) -> Verdict | None:
    for k in range(1, len(traj)):
        if traj[k][2] <= traj[k - 1][2]:
            return Verdict.fail("time_not_increasing", f"{name}'s waypoint {k} has t={traj[k][2]:g} s, not after "
                                f"waypoint {k - 1} at t={traj[k - 1][2]:g} s", step=k, robot=name, time=traj[k][2])
    return None


def _check_start(instance, name, robot, traj) -> Verdict | None:
    d = math.dist(traj[0][:2], robot.start)
    if d > START_TOL:
        return Verdict.fail("start_mismatch", f"{name} starts at ({traj[0][0]:g}, {traj[0][1]:g}), {d:.3f} m from "
                            f"its start ({robot.start[0]:g}, {robot.start[1]:g})", step=0, robot=name, time=traj[0][2])
    return None


def _check_goal(instance, name, robot, traj) -> Verdict | None:
    if rect_distance(traj[-1][:2], robot.goal) > GEOM_TOL:
        return Verdict.fail("goal_missed", f"{name} ends at ({traj[-1][0]:g}, {traj[-1][1]:g}), outside its goal "
                            f"rectangle {robot.goal}", step=len(traj) - 1, robot=name, time=traj[-1][2])
    return None


def _check_time_limit(instance, name, robot, traj) -> Verdict | None:
    if traj[-1][2] > instance.t_max + TIME_TOL:
        return Verdict.fail("time_limit", f"{name} arrives at t={traj[-1][2]:g} s, after the limit "
                            f"T={instance.t_max:g} s", step=len(traj) - 1, robot=name, time=traj[-1][2])
    return None


def _check_speed(instance, name, robot, traj) -> Verdict | None:
    for k in range(len(traj) - 1):
        a, b = traj[k], traj[k + 1]
        v = math.dist(a[:2], b[:2]) / (b[2] - a[2])
        if v > instance.v_max * (1 + SPEED_TOL):
            return Verdict.fail("speed_limit", f"{name}'s segment {k} (t={a[2]:g}..{b[2]:g} s) needs {v:.3f} m/s, over "
                                f"v_max={instance.v_max:g} m/s", step=k, robot=name, time=a[2])
    return None


def _check_workspace(instance, name, robot, traj) -> Verdict | None:
    xmin, ymin, xmax, ymax = instance.workspace
    r = robot.radius
    for k, (x, y, t) in enumerate(traj):
        if not (xmin + r - GEOM_TOL <= x <= xmax - r + GEOM_TOL and ymin + r - GEOM_TOL <= y <= ymax - r + GEOM_TOL):
            # The shrunk workspace is convex, so a segment leaves it only if an endpoint does.
            seg = max(0, k - 1)
            return Verdict.fail("out_of_workspace", f"{name}'s disk leaves the workspace at waypoint {k} "
                                f"(t={t:g} s, segment {seg})", step=seg, robot=name, time=t)
    return None


def _segments(traj):
    if len(traj) == 1:
        return [(traj[0], traj[0])]
    return list(zip(traj, traj[1:], strict=False))


def _rect(values: Sequence[float]) -> tuple[float, float, float, float]:
    """An [xmin, ymin, xmax, ymax] list as the planner's rectangle."""
    x0, y0, x1, y1 = values
    return (x0, y0, x1, y1)


def _check_obstacles(instance: MotionInstance, trajs, moved: Collection[str] | None = None) -> Verdict | None:
    """The earliest obstacle contact of any robot (of the `moved` ones only, when given)."""
    if not instance.obstacles:
        return None
    names, shapes = list(instance.obstacles), list(_motion_skills.obstacle_polygons(instance))
    worst: tuple[float, str, str, int] | None = None
    for rname, robot in instance.robots.items():
        if moved is not None and rname not in moved:
            continue
        limit = robot.radius + instance.clearance - GEOM_TOL
        segs = _segments(trajs[rname])
        lines = [shapely.LineString([a[:2], b[:2]]) if a[:2] != b[:2] else shapely.Point(a[:2]) for a, b in segs]
        # One vectorised distance matrix (segments x obstacles); only offending segments are walked.
        near = shapely.distance(np.asarray(lines, dtype=object)[:, None], np.asarray(shapes, dtype=object)[None, :])
        for hit in np.flatnonzero((near < limit).any(axis=1)):
            k = int(hit)
            d = near[k]
            for j in [j for j in range(len(shapes)) if d[j] < limit]:
                a, b = segs[k]
                s = first_contact(a[:2], b[:2], limit, shapes[j]) or 0.0
                t = a[2] + s * (b[2] - a[2])
                if worst is None or t < worst[0]:
                    worst = (t, rname, names[j], k)
            if worst is not None and worst[1] == rname:
                break  # later segments of this robot happen later
    if worst is None:
        return None
    t, rname, oname, k = worst
    need = instance.robots[rname].radius + instance.clearance
    what = f"within {need:g} m of" if instance.clearance > 0 else "into"
    return Verdict.fail("obstacle_collision", f"{rname} runs {what} obstacle {oname} on segment {k} at t={t:.3f} s",
                        step=k, robot=rname, time=t)


def _check_separation(instance: MotionInstance, trajs, moved: Collection[str] | None = None) -> Verdict | None:
    """The earliest loss of separation between any two robots (pairs with a `moved` robot only, when given)."""
    names = list(instance.robots)
    worst: tuple[float, str, str, float] | None = None
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if moved is not None and a not in moved and b not in moved:
                continue
            # The vectorised closed form clears most pairs; the exact walk names the earliest violation.
            if least_separation(trajs[a], trajs[b]) >= instance.separation - GEOM_TOL + 1e-12:
                continue
            hit = first_separation_violation(trajs[a], trajs[b], instance.separation, tol=GEOM_TOL)
            if hit is not None and (worst is None or hit[0] < worst[0]):
                worst = (hit[0], a, b, hit[1])
    if worst is None:
        return None
    t, a, b, d = worst
    k = segment_index_at(trajs[a], t)
    return Verdict.fail("robot_collision", f"{a} (segment {k}) and {b} come closer than {instance.separation:g} m at "
                        f"t={t:.3f} s (least distance {d:.3f} m)", step=k, robot=a, time=t)


def _new_segments_clear(instance: MotionInstance, before: Mapping[str, Sequence[Waypoint]],
                        trajs: Mapping[str, Sequence[Waypoint]], moved: Collection[str]) -> bool:
    """Whether a step's new segments break neither the obstacle nor the separation rule, checked where they
    can only break them: each moved robot's new segment against the obstacles, and each pair with a moved robot
    from the earliest time one of them moved. True means `_check_obstacles` and `_check_separation` pass on the
    moved robots (the state before was legal, so nothing earlier changed); False sends the step to them, which
    name the violation."""
    if instance.obstacles:
        polys = _motion_skills.obstacle_polygons(instance)
        for name in moved:
            a, b = trajs[name][-2], trajs[name][-1]
            seg = shapely.LineString([a[:2], b[:2]]) if a[:2] != b[:2] else shapely.Point(a[:2])
            limit = instance.robots[name].radius + instance.clearance - GEOM_TOL
            if float(shapely.distance(seg, polys).min()) < limit:
                return False
    names = list(instance.robots)
    for i, a_name in enumerate(names):
        for b_name in names[i + 1:]:
            starts = [before[n][-1][2] for n in (a_name, b_name) if n in moved]
            if starts and first_separation_violation(trajs[a_name], trajs[b_name], instance.separation,
                                                     t_from=min(starts), tol=GEOM_TOL) is not None:
                return False
    return True


def step_violation(instance: MotionInstance, before: Mapping[str, Sequence[Waypoint]],
                   trajs: Mapping[str, Sequence[Waypoint]], moved: Collection[str]) -> Verdict | None:
    """The first rule a step breaks (the `moved` robots' new waypoints in `trajs`), None when it breaks none."""
    for check in (_check_time_limit, _check_speed, _check_workspace):
        for name in moved:
            verdict = check(instance, name, instance.robots[name], trajs[name])
            if verdict is not None:
                return verdict
    if _new_segments_clear(instance, before, trajs, moved):
        return None
    # The state came from the initial state through legal steps, so only what moved can break a rule now:
    # the robots that did not act keep their checked trajectories, and so do the pairs of them.
    obstacle = _check_obstacles(instance, trajs, moved)
    return obstacle if obstacle is not None else _check_separation(instance, trajs, moved)
