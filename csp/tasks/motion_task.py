"""The Task the continuous motion families share (Path-Racecars, Path-Drones): reference solving, the time
limit of a generated instance and the incremental interface; the rules it judges by are csp.tasks.motion_rules."""

from __future__ import annotations

import json
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

from pydantic import BaseModel

from csp.geometry.visibility import closest_point_in_rect, rect_distance
from csp.motion import skills as _motion_skills
from csp.motion.exact import ExactPlanner, plan_exact
from csp.motion.prioritised import candidate_orders, plan_prioritised, visibility_roadmap
from csp.motion.problem import Trajectory
from csp.motion.roadmap import VisibilityPlanner
from csp.tasks.contract import IllegalAction, RankingHint, RejectedInstance, ReplayableTask, Task
from csp.tasks.models import Action, ParseError, Reference, Scoring, Verdict
from csp.tasks.motion_rules import (
    GEOM_TOL,
    SPEED_TOL,
    TIME_TOL,
    MotionInstance,
    MotionPlan,
    format_trajectories,
    motion_problem,
    parse_motion,
    step_violation,
    validate_motion,
)

WAIT_STEP = 0.5
PROVEN_REL = 1e-6  # a reference is proven when its cost is within this relative distance of the bound
T_FACTOR = 1.25  # T is this factor times the lower bound, rounded down
FIT_MARGIN = 1.05  # the generator's reference must fit T with this factor to spare


@dataclass(frozen=True)
class TimedPaths(RankingHint):
    """The candidates are timed moves of disk robots among obstacles, from a library that cannot hold the
    reference's waypoints: judge a move by the time it costs against the shortest static paths of `scene`."""

    scene: MotionInstance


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
        violation = step_violation(instance, state, trajs, seen)
        if violation is not None:
            raise IllegalAction(violation.code, violation.message)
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

    def ranking_hint(self, instance: MotionInstance) -> TimedPaths:
        return TimedPaths(scene=instance)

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
