"""Shared core of the continuous motion tasks (Path-Racecars, Path-Drones): models, parser, exact
validator, reference solving and the incremental interface.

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
import time
import unicodedata
from collections.abc import Collection, Mapping, Sequence
from typing import Any, Literal

import numpy as np
import shapely
from pydantic import BaseModel, ConfigDict, Field

from csp.geometry import first_contact, first_separation_violation, segment_index_at
from csp.geometry.trajectory import Waypoint, least_separation
from csp.geometry.visibility import closest_point_in_rect, rect_distance
from csp.motion import skills as _motion_skills
from csp.motion.exact import ExactPlanner, plan_exact
from csp.motion.prioritised import (
    candidate_orders,
    plan_prioritised,
    visibility_roadmap,
)
from csp.motion.problem import MotionProblem, RobotSpec, Trajectory
from csp.motion.roadmap import VisibilityPlanner
from csp.tasks.base import (
    Action,
    IllegalAction,
    Instance,
    ParseError,
    Plan,
    Reference,
    RejectedInstance,
    ReplayableTask,
    Scoring,
    Task,
    Verdict,
)
from csp.tasks.parsing import DuplicateKey, first_json_value

START_TOL = 0.01
TIME_TOL = 1e-6
SPEED_TOL = 1e-3
GEOM_TOL = 1e-6
WAIT_STEP = 0.5
PROVEN_REL = 1e-6  # a reference is proven when its cost is within this relative distance of the bound
T_FACTOR = 1.25  # T is this factor times the lower bound, rounded down
FIT_MARGIN = 1.05  # the generator's reference must fit T with this factor to spare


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


# -- reference solving -----------------------------------------------------------------------------
def _ceil(v: float, digits: int) -> float:
    scale = 10**digits
    return math.ceil(v * scale - 1e-7) / scale


def round_trajectory(traj: Trajectory, v_max: float, start: Sequence[float], digits: int) -> Trajectory:
    """Waypoints rounded to `digits` decimals; times rounded up so no segment gets faster."""
    out: Trajectory = [(float(start[0]), float(start[1]), 0.0)]
    for x, y, t in traj[1:]:
        p = (round(x, digits), round(y, digits))
        px, py, pt = out[-1]
        tt = max(_ceil(t, digits), _ceil(pt + math.dist(p, (px, py)) / v_max, digits), pt + 10**-digits)
        out.append((p[0], p[1], round(tt, digits)))
    return out


def plan_visibility(instance: MotionInstance, max_expansions: int = 6000) -> dict[str, Trajectory] | None:
    """Prioritised space-time plans on visibility-graph roadmaps: the first priority order that works."""
    problem = motion_problem(instance)
    planner = VisibilityPlanner(problem)
    roadmaps = {r.name: visibility_roadmap(planner.graph(r), r) for r in problem.robots}
    for order in candidate_orders(problem, roadmaps):
        plan = plan_prioritised(problem, roadmaps, order, max_expansions)
        if plan is not None:
            return plan
    return None


def round_close(traj: Trajectory, v_max: float, start: Sequence[float], digits: int = 7) -> Trajectory:
    """Waypoints rounded to `digits` decimals, each time rounded on its own (no creeping round-ups) but
    never so early that a segment exceeds half the speed slack: the clamped cost stays the planned one."""
    out: Trajectory = [(float(start[0]), float(start[1]), 0.0)]
    step = 10**-digits
    for x, y, t in traj[1:]:
        p = (round(x, digits), round(y, digits))
        px, py, pt = out[-1]
        least = pt + math.dist(p, (px, py)) / (v_max * (1 + SPEED_TOL / 2))
        tt = round(t, digits)
        if tt < least or tt <= pt:
            tt = max(_ceil(least, digits), round(pt + step, digits))
        out.append((p[0], p[1], round(tt, digits)))
    return out


def finish_reference(task: MotionTask, instance: MotionInstance, plan: dict[str, Trajectory] | None, solver: str,
                     started: float) -> Reference:
    """Round a planned schedule into answer text, check it exactly and wrap it as a Reference with
    the task's lower bound; proven when the cost is within a relative PROVEN_REL of the bound."""
    if plan is None:
        raise RuntimeError(f"{solver} found no plan for {instance.id}")
    bare = instance.model_copy(update={"reference": None})
    for digits, rounder in ((7, round_close), (6, round_trajectory), (4, round_trajectory)):
        rounded = {n: rounder(traj, instance.v_max, instance.robots[n].start, digits) for n, traj in plan.items()}
        answer = format_trajectories(rounded, digits)
        verdict = task.check(bare, answer)
        if verdict.valid:
            break
    else:
        raise RuntimeError(f"{solver}'s plan for {instance.id} fails validation: {verdict.message}")
    lb, method = task.lower_bound(instance)
    cost = verdict.metrics["cost"]
    lb = math.floor(lb * 1e9) / 1e9
    if lb > cost:
        raise ArithmeticError(f"{instance.id}: lower bound {lb} above the validated cost {cost}: unsound bound")
    return Reference(answer=answer, cost=cost, lower_bound=lb, bound_method=method,
                     proven=cost <= lb * (1 + PROVEN_REL), solver=solver,
                     seconds=round(time.perf_counter() - started, 3))


def bind_time_limit(task: MotionTask, instance: MotionInstance) -> MotionInstance:
    """The instance with T set by the generation rules, without a reference (freezing solves it once);
    RejectedInstance when a rule fails. Rules: the straight lines to the goal centres at v_max, all
    robots at once, are invalid; T = 1.25 x the lower bound rounded down to 0.01 s (so T <= 1.25 x
    the reference); with several robots, the fully sequential schedule (one robot moving at a time,
    each on its exact shortest path) misses T; the exact planner's schedule for its first robot order
    fits T with 5 % to spare (a check of the draw: its plan is not kept)."""
    loose = instance.model_copy(update={"t_max": 1e6, "reference": None})
    straight = {}
    for name, r in instance.robots.items():
        centre = ((r.goal[0] + r.goal[2]) / 2, (r.goal[1] + r.goal[3]) / 2)
        straight[name] = [[r.start[0], r.start[1], 0.0],
                          [centre[0], centre[1], math.dist(r.start, centre) / instance.v_max]]
    if task.check(loose, json.dumps(straight)).valid:
        raise RejectedInstance("straight lines at v_max already solve it")
    bound, _method = task.lower_bound(loose)
    t_max = math.floor((T_FACTOR * bound - 1e-9) * 100) / 100
    bound_inst = instance.model_copy(update={"t_max": t_max, "reference": None})
    if len(instance.robots) > 1:
        problem = motion_problem(bound_inst)
        exact = task.exact_planner(bound_inst)
        sequential = sum(exact.reachable_path(r).length for r in problem.robots) / instance.v_max
        if sequential <= t_max:
            raise RejectedInstance(f"one robot at a time fits T ({sequential:.2f} s <= {t_max:g} s)")
    try:
        first = task.solve(bound_inst, planner="exact:first")
    except RuntimeError as exc:
        raise RejectedInstance(str(exc)) from exc
    if first.cost * FIT_MARGIN > t_max:
        raise RejectedInstance(f"the reference ({first.cost:.2f} s) does not fit T = {t_max:g} s with margin")
    return bound_inst


# -- the shared Task -------------------------------------------------------------------------------
class MotionTask(Task[MotionInstance, MotionPlan], ReplayableTask[MotionInstance, MotionPlan]):
    """Everything the two motion tasks share; subclasses add the generator and the prompt wording."""

    instance_model = MotionInstance
    plan_model = MotionPlan
    multi_robot = True
    motion = True
    step_limit = 30
    robot_word = "robot"

    def __init__(self) -> None:
        self._planners: dict[str, VisibilityPlanner] = {}
        self._exact: dict[str, ExactPlanner] = {}

    def symmetry_key(self, instance: MotionInstance) -> str:
        """The workspace, each robot's start, goal and radius and each obstacle's vertices, all
        without names: robots and obstacles are only names."""
        robots = sorted(repr(r.model_dump(mode="json")) for r in instance.robots.values())
        obstacles = sorted(repr(v) for v in instance.obstacles.values())
        rest = instance.model_dump(mode="json", exclude={"id", "seed", "tier", "reference", "robots", "obstacles"})
        return repr((robots, obstacles, sorted(rest.items())))

    def exact_planner(self, instance: MotionInstance) -> ExactPlanner:
        """The instance's exact planner, shared by its bound and its reference (a few kept)."""
        key = repr((instance.workspace, instance.robots, instance.obstacles, instance.clearance,
                    instance.separation, instance.v_max))
        if key not in self._exact:
            if len(self._exact) >= 4:
                self._exact.pop(next(iter(self._exact)))
            self._exact[key] = ExactPlanner(motion_problem(instance), GEOM_TOL)
        return self._exact[key]

    def parse(self, text: str) -> MotionPlan | ParseError:
        return parse_motion(text)

    def validate(self, instance: MotionInstance, plan: MotionPlan, scoring: Scoring = Scoring.STRICT) -> Verdict:
        return validate_motion(instance, plan, scoring)

    def format_answer(self, instance: MotionInstance, plan: MotionPlan) -> str:
        return format_trajectories(plan.trajectories, 6)

    def solve(self, instance: MotionInstance, budget_s: float | None = None, planner: str = "exact") -> Reference:
        """Reference plan: `exact` (default: exact tangent-graph paths), `visibility` (polygonal
        visibility graph) or `ompl:<RRTstar|BITstar|PRMstar|...>` paths, all scheduled by
        prioritised space-time search; `exact` falls back to `visibility` when it finds no schedule."""
        started = time.perf_counter()
        if planner in ("exact", "exact:first"):
            exact = self.exact_planner(instance)
            plan = plan_exact(motion_problem(instance), exact, self.order_hints(instance, exact),
                              max_orders=1 if planner == "exact:first" else None)
            if plan is None:
                plan, planner = plan_visibility(instance), "exact+visibility"
        elif planner == "visibility":
            plan = plan_visibility(instance)
        elif planner.startswith("ompl:"):
            from csp.motion.ompl_planner import plan_ompl

            plan = plan_ompl(motion_problem(instance), planner.split(":", 1)[1], budget_s or 1.0)
        else:
            raise ValueError(f"unknown planner {planner!r}; use 'exact', 'visibility' or 'ompl:BITstar' / ...")
        return finish_reference(self, instance, plan, planner, started)

    def lower_bound(self, instance: MotionInstance) -> tuple[float, str]:
        """A sound makespan bound and how it was obtained: each robot's exact shortest path (tangent
        graph with arcs, validator slack applied) over v_max, the slowest robot's."""
        problem = motion_problem(instance)
        exact = self.exact_planner(instance)
        value = max(exact.length_bound(r) for r in problem.robots) / instance.v_max
        return value, ("max over robots of the exact shortest path of the disk among the obstacles (tangent graph "
                       "with circular arcs, margin and goal widened by the validator's 1e-6 m slack) over v_max")

    def order_hints(self, instance: MotionInstance, exact: ExactPlanner) -> list[list[str]]:
        """Priority orders worth trying first (task-specific); none by default."""
        return []

    # -- prompt pieces ---------------------------------------------------------------------------
    def describe_scene(self, instance: MotionInstance) -> str:
        w = instance.workspace
        lines = [f"Workspace: the rectangle x in [{w[0]:g}, {w[2]:g}], y in [{w[1]:g}, {w[3]:g}] (metres).",
                 f"Maximum speed v_max = {instance.v_max:g} m/s; every {self.robot_word} must be in its goal by "
                 f"T = {instance.t_max:g} s."]
        lines.append(f"{self.robot_word.capitalize()}s (disks; goal rectangles are [xmin, ymin, xmax, ymax] for the "
                     "disk's centre):")
        for name, r in instance.robots.items():
            lines.append(f"- {name}: start ({r.start[0]:g}, {r.start[1]:g}), radius {r.radius:g}, goal {r.goal}")
        if instance.obstacles:
            lines.append("Obstacles (convex polygons, vertices counter-clockwise):")
            for name, poly in instance.obstacles.items():
                lines.append(f"- {name}: " + ", ".join(f"({x:g}, {y:g})" for x, y in poly))
        return "\n".join(lines)

    def answer_rules(self, instance: MotionInstance) -> str:
        word = self.robot_word
        margin = (f"keep at least {instance.clearance:g} m away from every obstacle" if instance.clearance > 0
                  else "never touch an obstacle")
        return (
            f"Rules: each {word} moves in straight lines between its waypoints at constant speed and rests at its last "
            f"waypoint afterwards. The first waypoint is its start at t = 0; times strictly increase; no segment may "
            f"be faster than v_max; the last waypoint lies in its goal rectangle at a time <= T. Its disk must stay "
            f"inside the workspace and {margin} at every moment, not only at the waypoints. "
            f"At every moment the centres of any two {word}s must be at least {instance.separation:g} m apart.\n"
            f"Answer format: a JSON object mapping each {word} name to its list of [x, y, t] waypoints. For example, "
            f"in an empty 4 x 4 workspace a {word} named r1 with radius 0.2 starting at (1, 1) with goal "
            f"[2.5, 0.5, 3.5, 1.5] and v_max = 1 could answer {{\"r1\": [[1, 1, 0], [2, 1.5, 1.2], [3, 1, 2.4]]}}.\n"
            "Think it through, then give the final answer wrapped in <<< and >>>.")

    def prompt(self, instance: MotionInstance) -> str:
        return f"{self.describe_scene(instance)}\n\n{self.answer_rules(instance)}"

    # -- incremental interface -------------------------------------------------------------------
    # A state is a dict robot -> tuple of waypoints so far. An action appends one waypoint to one
    # robot, reached in a straight line at full speed from its last waypoint (`move`), or holds the
    # robot where it is for WAIT_STEP seconds (`wait`). The targets offered come from a skill library
    # built from the instance's geometry alone (csp.motion.skills), never from a planner.
    def planner(self, instance: MotionInstance) -> VisibilityPlanner:
        key = f"{instance.id}:{instance.seed}"
        if key not in self._planners:
            self._planners[key] = VisibilityPlanner(motion_problem(instance))
        return self._planners[key]

    def initial_state(self, instance: MotionInstance) -> dict[str, tuple[tuple[float, float, float], ...]]:
        return {n: ((r.start[0], r.start[1], 0.0),) for n, r in instance.robots.items()}

    def _target_waypoint(self, instance: MotionInstance, state, action: Action) -> tuple[float, float, float]:
        last = state[action.robot][-1]
        data = action.data or {}
        if data.get("kind") == "wait":
            return (last[0], last[1], last[2] + float(data.get("duration", WAIT_STEP)))
        x, y = data["to"]
        d = math.dist((x, y), last[:2])
        return (float(x), float(y), last[2] + max(d / instance.v_max, 1e-6))

    def legal_actions(self, instance: MotionInstance, state) -> list[Action]:
        """Each robot's skills from the geometry-only library (csp.motion.skills) that the rules allow now."""
        actions: list[Action] = []
        for robot, skill in _motion_skills.offered(instance, state):
            if skill.kind == "wait":
                actions.append(Action(text=f"{robot} wait {_motion_skills.WAIT_STEP:g} s", robot=robot,
                                      data={"kind": "wait", "duration": _motion_skills.WAIT_STEP}))
            else:
                assert skill.to is not None  # a move skill always names its point
                x, y = skill.to
                actions.append(Action(text=f"{robot} -> [{x:.4f}, {y:.4f}]", robot=robot,
                                      data={"kind": "move", "to": [x, y]}))
        return actions

    def apply_step(self, instance: MotionInstance, state, actions: list[Action]):
        seen: set[str] = set()
        new = dict(state)
        for act in actions:
            if act.robot not in instance.robots:
                raise IllegalAction("unknown_robot", f"{act.robot} is not a robot of this instance")
            if act.robot in seen:
                raise IllegalAction("duplicate_robot", f"{act.robot} acts twice in one step")
            seen.add(act.robot)
            try:
                wp = self._target_waypoint(instance, state, act)
            except (KeyError, TypeError, ValueError) as exc:
                raise IllegalAction("malformed", f"unreadable action {act.text!r}") from exc
            new[act.robot] = tuple(state[act.robot]) + (wp,)
        trajs = {n: list(t) for n, t in new.items()}
        for check in (_check_time_limit, _check_speed, _check_workspace):
            for name in seen:
                verdict = check(instance, name, instance.robots[name], trajs[name])
                if verdict is not None:
                    raise IllegalAction(verdict.code, verdict.message)
        if _new_segments_clear(instance, state, trajs, seen):
            return new
        # The state came from the initial state through legal steps, so only what moved can break a rule now:
        # the robots that did not act keep their checked trajectories, and so do the pairs of them.
        for verdict in (_check_obstacles(instance, trajs, seen), _check_separation(instance, trajs, seen)):
            if verdict is not None:
                raise IllegalAction(verdict.code, verdict.message)
        return new

    def is_goal(self, instance: MotionInstance, state) -> bool:
        return all(rect_distance(state[n][-1][:2], r.goal) <= GEOM_TOL for n, r in instance.robots.items())

    def distance_to_goal(self, instance: MotionInstance, state) -> float:
        return sum(rect_distance(state[n][-1][:2], r.goal) for n, r in instance.robots.items()) / instance.v_max

    def assemble(self, instance: MotionInstance, steps: list[list[Action]]) -> str:
        state = self.initial_state(instance)
        for step in steps:
            for act in step:
                if act.robot in state:
                    try:
                        state[act.robot] = tuple(state[act.robot]) + (self._target_waypoint(instance, state, act),)
                    except (KeyError, TypeError, ValueError):
                        continue
        rounded = {n: round_trajectory(list(t), instance.v_max, t[0][:2], 6) for n, t in state.items()}
        return format_trajectories(rounded, 6)

    def describe_state(self, instance: MotionInstance, state) -> str:
        lines = []
        for n, r in instance.robots.items():
            x, y, t = state[n][-1]
            where = "in its goal" if rect_distance((x, y), r.goal) <= GEOM_TOL else (
                f"{rect_distance((x, y), r.goal):.2f} m from its goal, nearest goal point "
                f"{tuple(round(v, 3) for v in closest_point_in_rect((x, y), r.goal))}")
            lines.append(f"{n} at ({x:.3f}, {y:.3f}) at t={t:.3f} s, {where}")
        return "\n".join(lines)

    def plan_steps(self, instance: MotionInstance, plan: MotionPlan) -> list[list[Action]]:
        """Each robot's segments as full-speed moves and waits (a slow segment is a wait, then a move),
        cut at every time any robot's move or wait ends, so each joint step takes every robot still
        under way to the same time (a step never judges one robot's future against another's past)."""
        pieces = {name: _pieces(instance, traj) for name, traj in plan.trajectories.items()}
        cuts = sorted({piece.end for robot in pieces.values() for piece in robot})
        steps: list[list[Action]] = []
        start = 0.0
        for end in cuts:
            step = []
            for name, robot in pieces.items():
                piece = next((p for p in robot if p.start <= start + TIME_TOL and p.end >= end - TIME_TOL), None)
                if piece is None or end - start <= TIME_TOL:
                    continue
                if piece.kind == "wait":
                    pause = end - start  # unrounded: rounding every cut would add up over a long plan
                    step.append(Action(text=f"{name} wait {pause:g} s", robot=name,
                                       data={"kind": "wait", "duration": pause}))
                else:
                    x, y = piece.at(end)
                    step.append(Action(text=f"{name} -> [{x:.4f}, {y:.4f}]", robot=name,
                                       data={"kind": "move", "to": [x, y]}))
            if step:
                steps.append(step)
            start = end
        return steps


class _Piece(BaseModel):
    """One full-speed move or one wait of a robot's plan, over [start, end] seconds."""

    kind: Literal["move", "wait"]
    start: float
    end: float
    origin: tuple[float, float]
    to: tuple[float, float]

    def at(self, t: float) -> tuple[float, float]:
        """Where the robot is at time `t` within the piece (the end point at its end)."""
        if t >= self.end:
            return self.to
        share = (t - self.start) / (self.end - self.start)
        return (self.origin[0] + share * (self.to[0] - self.origin[0]), self.origin[1] + share * (self.to[1] - self.origin[1]))


def _pieces(instance: MotionInstance, traj: list[tuple[float, float, float]]) -> list[_Piece]:
    """A trajectory as the moves and waits the step-wise interface offers: each segment slower than
    v_max is a wait, then a move at v_max (the times are the ones replaying those actions gives)."""
    pieces: list[_Piece] = []
    t = traj[0][2] if traj else 0.0
    for (x0, y0, t0), (x1, y1, t1) in zip(traj, traj[1:], strict=False):
        travel = math.dist((x0, y0), (x1, y1)) / instance.v_max
        if t1 - t0 - travel > TIME_TOL:
            pause = round(t1 - t0 - travel, 6) if travel > 0 else round(t1 - t0, 6)
            pieces.append(_Piece(kind="wait", start=t, end=t + pause, origin=(x0, y0), to=(x0, y0)))
            t += pause
        if travel > 0:
            pieces.append(_Piece(kind="move", start=t, end=t + max(travel, 1e-6), origin=(x0, y0), to=(x1, y1)))
            t += max(travel, 1e-6)
    return pieces
