"""The step-wise oracle's coordinated plan for a path instance: each robot's route over its skill library.

Harness-side only (the oracle may read the instance; the methods' candidates do not change). Prioritised
space-time search (Erdmann & Lozano-Pérez, 1987; Silver, 2005): robots in an order, each robot's route
searched by A* over (library point, time, step) with the robots already planned as moving obstacles. The
joint steps are lockstep (step k holds every robot's k-th skill, lower priority first), so a route is
searched against the checks the step-wise execution applies: in step k the robot's k skills (resting after)
keep `separation` from a higher robot's k skills, and, since it acts before that robot in the step, from
its k - 1 skills. A plan is trusted only after it has been executed through the task's own step checks
(`legal_actions` and `apply_step` of every prefix of every step, as SayCan builds a step and HMAS-2 proposes
it); else None, and the oracle ranks by its greedy rule.
"""

from __future__ import annotations

import heapq
import itertools
import math
import random
import threading
from collections.abc import Callable
from typing import Any

from csp.episode import by_text, try_step
from csp.geometry import first_separation_violation
from csp.geometry.visibility import rect_distance
from csp.motion import skills
from csp.tasks.base import Action, StepwiseTask
from csp.tasks.motion_rules import GEOM_TOL, MotionInstance

Waypoint = tuple[float, float, float]
Heuristic = Callable[[str, tuple[float, float]], float]  # a lower bound on the seconds left to the goal

MAX_EXPANSIONS = 4000  # search nodes per robot and order before the order is given up
MAX_ORDERS = 40  # robot orders tried
MAX_ROUTES = 120  # robot routes searched per instance (over all orders) before the greedy rule takes over


def action_text(robot: str, skill: skills.Skill) -> str:
    """The skill's text as the task's `legal_actions` words it."""
    if skill.kind == "wait":
        return f"{robot} wait {skills.WAIT_STEP:g} s"
    assert skill.to is not None
    return f"{robot} -> [{skill.to[0]:.4f}, {skill.to[1]:.4f}]"


# A robot's route by steps: entry k is its trajectory after joint step k (entry 0 its start); a step it
# sits out repeats the entry. After its last entry the trajectory stays as it is.
Stepped = list[tuple[Waypoint, ...]]


def _at(route: Stepped, k: int) -> tuple[Waypoint, ...]:
    """The trajectory after joint step k (it rests at the end)."""
    return route[min(k, len(route) - 1)]


def _moved_from(route: Stepped, k: int) -> float | None:
    """When the robot's skill of step k begins, None if it sits step k out."""
    if k >= len(route) or len(route[k]) == len(route[k - 1]):
        return None
    return route[k - 1][-1][2]


def _route(instance: MotionInstance, robot: str, planned: dict[str, Stepped], waiting: list[Waypoint],
           max_steps: int, heuristic: Heuristic) -> Stepped | None:
    """A* over (point, time, step) for `robot` against the planned robots' step checks (module docstring)."""
    spec = instance.robots[robot]
    sep = instance.separation + skills.TOL
    start: tuple[Waypoint, ...] = ((spec.start[0], spec.start[1], 0.0),)
    workspace, obstacles = tuple(instance.workspace), skills._obstacles(instance)
    counter = itertools.count()
    frontier: list[tuple[float, int, Stepped]] = [(heuristic(robot, (spec.start[0], spec.start[1])), next(counter), [start])]
    closed: set[tuple[float, float, int, int]] = set()
    expansions = 0
    while frontier and expansions < MAX_EXPANSIONS:
        _, _, route = heapq.heappop(frontier)
        traj, k = route[-1], len(route) - 1
        last = traj[-1]
        node = (round(last[0], 4), round(last[1], 4), round(last[2] / 0.05), k)
        if node in closed:
            continue
        closed.add(node)
        expansions += 1
        if rect_distance(last[:2], spec.goal) <= GEOM_TOL and _rests_clear(route, planned, sep):
            return route
        if k >= max_steps:
            continue
        h_here = heuristic(robot, (last[0], last[1]))
        if any(_moved_from(other, k + 1) is not None for other in planned.values()):
            sat_out = [*route, traj]  # sit the step out while a planned robot acts in it
            if _clear(sat_out, planned, waiting, sep, k + 1):
                heapq.heappush(frontier, (last[2] + h_here + 1e-3, next(counter), sat_out))
        for skill, ok in skills._static_moves(workspace, obstacles, spec.radius, instance.clearance,
                                               tuple(spec.goal), (last[0], last[1])):
            if not ok:
                continue
            wp = skills._waypoint(instance, last, skill)
            if wp[2] > instance.t_max + skills.TOL:
                continue
            h = heuristic(robot, (wp[0], wp[1]))
            if not (math.isfinite(h) and wp[2] + h <= instance.t_max + skills.TOL):
                continue
            moved = [*route, (*traj, wp)]
            if _clear(moved, planned, waiting, sep, k + 1):
                heapq.heappush(frontier, (wp[2] + h, next(counter), moved))
    return None


def _clear(mine: Stepped, planned: dict[str, Stepped], waiting: list[Waypoint], sep: float, k: int) -> bool:
    """The checks of step k between the robot and each planned robot, the pair's trajectories resting after
    their ends: the whole step's (both after step k, from the earlier of their skills' starts); the offer of
    the robot's skill (against the other after step k - 1, from its start: the candidates are listed at the
    step's start, and so is the step built the robot first); the offer of the other's next skill (against
    the robot after step k). In step 1 the robot's skill is offered only clear of the robots not yet planned
    (`waiting`), who rest at their starts."""
    own = _moved_from(mine, k)
    for other in planned.values():
        theirs, later = _moved_from(other, k), _moved_from(other, k + 1)
        checks = [(_at(other, k), min(t for t in (own, theirs) if t is not None))] if own is not None or \
            theirs is not None else []
        if own is not None:
            checks.append((_at(other, k - 1), own))
        if later is not None:
            checks.append((other[k + 1], later))
        for traj, t_from in checks:
            if not _apart(mine[k], traj, sep, t_from) and \
                    first_separation_violation(mine[k], traj, sep, t_from=t_from) is not None:
                return False
    if k == 1 and own is not None:
        return all(first_separation_violation(mine[1], [start], sep) is None for start in waiting)
    return True


def _apart(a: tuple[Waypoint, ...], b: tuple[Waypoint, ...], sep: float, t_from: float) -> bool:
    """Whether the boxes around the two trajectories' waypoints from t_from on are `sep` apart (so no
    separation check is needed: a robot stays inside the box of the waypoints it moves between)."""
    ax0, ay0, ax1, ay1 = _tail_box(a, t_from)
    bx0, by0, bx1, by1 = _tail_box(b, t_from)
    dx, dy = max(bx0 - ax1, ax0 - bx1, 0.0), max(by0 - ay1, ay0 - by1, 0.0)
    return dx * dx + dy * dy >= sep * sep


def _tail_box(traj: tuple[Waypoint, ...], t_from: float) -> tuple[float, float, float, float]:
    """The box around the waypoints from the last one before t_from to the end (time runs forward)."""
    x0 = x1 = traj[-1][0]
    y0 = y1 = traj[-1][1]
    for x, y, t in reversed(traj[:-1]):
        x0, x1, y0, y1 = min(x0, x), max(x1, x), min(y0, y), max(y1, y)
        if t < t_from:
            break
    return x0, y0, x1, y1


def _rests_clear(mine: Stepped, planned: dict[str, Stepped], sep: float) -> bool:
    """Resting at its goal, the robot keeps `sep` from every step a planned robot takes after its last."""
    for other in planned.values():
        for j in range(len(mine), len(other)):
            start = _moved_from(other, j)
            if start is not None and first_separation_violation(mine[-1], other[j], sep, t_from=start) is not None:
                return False
    return True


def _first_order(instance: MotionInstance, heuristic: Heuristic) -> list[str]:
    """The first robot order tried: the longest estimated route first."""
    return sorted(instance.robots, key=lambda n: -heuristic(n, (instance.robots[n].start[0], instance.robots[n].start[1])))


def _steps(task: StepwiseTask[Any], instance: MotionInstance, routes: dict[str, Stepped],
           order: list[str]) -> list[list[Action]] | None:
    """The routes as joint steps, executed through the task's checks; None if any check fails."""
    state = task.initial_state(instance)
    steps: list[list[Action]] = []
    for k in range(1, max(len(r) for r in routes.values())):
        legal = by_text(task.legal_actions(instance, state))
        step: list[Action] = []
        for robot in reversed(order):  # lower priority first, as the routes were searched
            route = routes[robot]
            if _moved_from(route, k) is None:
                continue
            text = action_text(robot, _skill(route[k][-2], route[k][-1]))
            if text not in legal:
                return None
            step.append(legal[text])
            if try_step(task, instance, state, step)[1] is not None:
                return None
        if not step:
            return None
        state = task.apply_step(instance, state, step)
        steps.append(step)
    return steps if task.is_goal(instance, state) else None


def _skill(before: Waypoint, after: Waypoint) -> skills.Skill:
    """The skill that takes a robot from one waypoint of its route to the next."""
    if (before[0], before[1]) == (after[0], after[1]):
        return skills.Skill(kind="wait")
    return skills.Skill(kind="move", to=(after[0], after[1]))


def coordinated(task: StepwiseTask[Any], instance: MotionInstance, estimate: Heuristic,
                max_steps: int) -> list[list[Action]] | None:
    """Joint steps that take every robot to its goal, checked step by step, or None when none was found.

    A robot whose route is not found goes first in the next order tried (adaptive priorities, after
    Bennewitz, Burgard & Thrun, 2002), an order tried before is replaced by a shuffle, for at most
    MAX_ORDERS orders or MAX_ROUTES routes searched (a count, not a clock, so a run repeats)."""
    known: dict[tuple[str, float, float], float] = {}

    def remembered(robot: str, p: tuple[float, float]) -> float:
        key = (robot, round(p[0], 6), round(p[1], 6))
        if key not in known:
            known[key] = estimate(robot, p)
        return known[key]

    heuristic = remembered  # asked again for the same points by every order and every node
    order, tried = _first_order(instance, heuristic), set[tuple[str, ...]]()
    searched = 0
    shuffled = random.Random(instance.id)  # a fixed sequence per instance, so a run repeats
    while len(tried) < MAX_ORDERS and searched < MAX_ROUTES:
        if tuple(order) in tried:
            order = shuffled.sample(order, len(order))
            continue
        tried.add(tuple(order))
        routes: dict[str, Stepped] = {}
        for robot in order:
            waiting: list[Waypoint] = [(instance.robots[r].start[0], instance.robots[r].start[1], 0.0)
                                       for r in order if r != robot and r not in routes]
            route = _route(instance, robot, routes, waiting, max_steps, heuristic)
            searched += 1
            if route is None:
                order = [robot, *(r for r in order if r != robot)]
                break
            routes[robot] = route
        else:
            steps = _steps(task, instance, routes, order)
            if steps is not None and len(steps) <= max_steps:
                return steps
            order = order[1:] + order[:1]
    return None


_PLANS: dict[tuple[int, int], tuple[Any, MotionInstance, list[list[Action]] | None]] = {}
_LOCK = threading.Lock()


def plan_for(task: StepwiseTask[Any], instance: MotionInstance, heuristic: Heuristic,
             max_steps: int) -> list[list[Action]] | None:
    """The instance's coordinated plan, searched on its first request and kept (task and instance held with it)."""
    key = (id(task), id(instance))
    with _LOCK:
        kept = _PLANS.get(key)
    if kept is not None and kept[0] is task and kept[1] is instance:
        return kept[2]
    steps = coordinated(task, instance, heuristic, max_steps)
    with _LOCK:
        _PLANS[key] = (task, instance, steps)
        while len(_PLANS) > 256:
            _PLANS.pop(next(iter(_PLANS)))
    return steps
