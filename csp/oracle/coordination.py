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

The search's cost is its checks (hundreds of thousands on an eight-drone instance), so each is read once:
a planned robot's trajectories per route search (`_Planned`), a step's checks per node for all its skills
(`_step_checks`), a robot's skills at a point per instance (`_Move`); a box test passes a planned robot far
away, and the exact check keeps csp.geometry's arithmetic on the same intervals (`_violates`), so a faster
search finds the same plan.
"""

from __future__ import annotations

import bisect
import heapq
import itertools
import math
import random
import threading
from collections.abc import Callable
from typing import Any

from pydantic import BaseModel, Field

from csp.episode import by_text, try_step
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


def _moved_from(route: Stepped, k: int) -> float | None:
    """When the robot's skill of step k begins, None if it sits step k out."""
    if k >= len(route) or len(route[k]) == len(route[k - 1]):
        return None
    return route[k - 1][-1][2]


class _Move:
    """A skill a robot may take from a point whatever the others do: where it ends, how long it takes, and the
    cost-to-go estimate there (asked when first needed)."""

    __slots__ = ("x", "y", "dt", "h")

    def __init__(self, instance: MotionInstance, last: Waypoint, skill: skills.Skill):
        self.x, self.y, t = skills._waypoint(instance, (last[0], last[1], 0.0), skill)
        self.dt = t  # its duration: skills._waypoint adds it to the start time, here 0
        self.h: float | None = None


def _route(instance: MotionInstance, robot: str, planned: dict[str, Stepped], waiting: list[Waypoint],
           max_steps: int, heuristic: Heuristic, library: dict[tuple[str, float, float], list[_Move]]) -> Stepped | None:
    """A* over (point, time, step) for `robot` against the planned robots' step checks (module docstring);
    `library` keeps each robot's skills allowed at a point whatever the others do, for every search."""
    spec = instance.robots[robot]
    sep = instance.separation + skills.TOL
    others = [_Planned(route) for route in planned.values()]
    start: tuple[Waypoint, ...] = ((spec.start[0], spec.start[1], 0.0),)
    workspace, obstacles = tuple(instance.workspace), skills._obstacles(instance)
    limit = instance.t_max + skills.TOL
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
        if rect_distance(last[:2], spec.goal) <= GEOM_TOL and _rests_clear(route, others, sep):
            return route
        if k >= max_steps:
            continue
        h_here = heuristic(robot, (last[0], last[1]))
        if any(other.moved(k + 1) is not None for other in others):
            sat_out = [*route, traj]  # sit the step out while a planned robot acts in it
            if _clear(traj, _step_checks(others, None, k + 1), waiting, sep, k + 1, None):
                heapq.heappush(frontier, (last[2] + h_here + 1e-3, next(counter), sat_out))
        plan = _step_checks(others, last[2], k + 1)  # the same for every skill the robot may take in step k + 1
        here = (robot, last[0], last[1])
        if here not in library:
            library[here] = [_Move(instance, last, skill) for skill, ok in skills._static_moves(
                workspace, obstacles, spec.radius, instance.clearance, tuple(spec.goal), (last[0], last[1])) if ok]
        for move in library[here]:
            wp = (move.x, move.y, last[2] + move.dt)  # as skills._waypoint makes it
            if wp[2] > limit:
                continue
            if move.h is None:  # asked when first needed, as every node asked before
                move.h = heuristic(robot, (move.x, move.y))
            h = move.h
            if not (math.isfinite(h) and wp[2] + h <= limit):
                continue
            after = (*traj, wp)
            if _clear(after, plan, waiting, sep, k + 1, last[2]):
                heapq.heappush(frontier, (wp[2] + h, next(counter), [*route, after]))
    return None


class _Track:
    """A trajectory with what the checks read of it: its waypoints' times and (`boxed`) the box around each of
    its tails, computed once for a planned robot's trajectory that thousands of nodes are checked against."""

    __slots__ = ("traj", "times", "boxes", "asked")

    def __init__(self, traj: tuple[Waypoint, ...], *, boxed: bool = True):
        self.traj = traj
        self.times = [w[2] for w in traj]
        self.boxes: list[tuple[float, float, float, float]] = []
        self.asked: dict[float, tuple[float, float, float, float]] = {}  # unboxed: the tails asked for so far
        if boxed:
            x0 = x1 = traj[-1][0]
            y0 = y1 = traj[-1][1]
            for x, y, _t in reversed(traj):
                x0, x1, y0, y1 = min(x0, x), max(x1, x), min(y0, y), max(y1, y)
                self.boxes.append((x0, y0, x1, y1))
            self.boxes.reverse()

    def tail_box(self, t_from: float) -> tuple[float, float, float, float]:
        """The box around the waypoints from the last one before t_from (at least the last two) to the end."""
        if not self.boxes:
            if t_from not in self.asked:
                self.asked[t_from] = _tail_box(self.traj, t_from)
            return self.asked[t_from]
        return self.boxes[max(0, min(bisect.bisect_left(self.times, t_from) - 1, len(self.times) - 2))]


class _Planned:
    """A planned robot's route as the checks read it: its trajectory after each step, when each step's skill
    begins, and the box of its whole trajectory's waypoints (the last entry: every entry is a prefix of it)."""

    __slots__ = ("tracks", "starts", "whole", "ends")

    def __init__(self, route: Stepped):
        made: dict[int, _Track] = {}
        for traj in route:  # a step sat out repeats its trajectory: one track for both
            if id(traj) not in made:
                made[id(traj)] = _Track(traj)
        self.tracks = [made[id(traj)] for traj in route]
        self.starts = [None, *(_moved_from(route, k) for k in range(1, len(route)))]
        self.whole = self.tracks[-1]
        self.ends = [len(traj) - 1 for traj in route]  # the whole trajectory's index where entry k ends

    def at(self, k: int) -> _Track:
        """The trajectory after joint step k (it rests at the end)."""
        return self.tracks[min(k, len(self.tracks) - 1)]

    def moved(self, k: int) -> float | None:
        """When the robot's skill of step k begins, None if it sits step k out."""
        return self.starts[k] if k < len(self.starts) else None

    def box(self, t_from: float, k: int) -> tuple[float, float, float, float]:
        """The box of where the robot is from t_from until the end of step k (it rests after): around the
        waypoints from the last one before t_from to the end of entry k."""
        times, traj = self.whole.times, self.whole.traj
        upto = self.ends[min(k, len(self.ends) - 1)]
        first = min(upto, max(0, bisect.bisect_left(times, t_from) - 1))
        x0 = x1 = traj[upto][0]
        y0 = y1 = traj[upto][1]
        for x, y, _t in traj[first:upto]:
            x0, x1, y0, y1 = min(x0, x), max(x1, x), min(y0, y), max(y1, y)
        return x0, y0, x1, y1


# One planned robot's checks of a step: the box of where it is while they apply, the earliest time they read,
# and each check's trajectory of it with the time it applies from.
_Checks = tuple[tuple[float, float, float, float], float, list[tuple[_Track, float]]]


def _step_checks(others: list[_Planned], own: float | None, k: int) -> list[_Checks]:
    """The checks of step k between the robot and each planned robot, for a robot whose skill of step k begins
    at `own` (None: it sits step k out), the pair's trajectories resting after their ends: the whole step's
    (both after step k, from the earlier of their skills' starts); the offer of the robot's skill (against the
    other after step k - 1, from its start: the candidates are listed at the step's start, and so is the step
    built the robot first); the offer of the other's next skill (against the robot after step k)."""
    found = []
    for other in others:
        theirs, later = other.moved(k), other.moved(k + 1)
        checks: list[tuple[_Track, float]] = []
        begun = [t for t in (own, theirs) if t is not None]
        if begun:
            checks.append((other.at(k), min(begun)))
        if own is not None and (theirs is not None or other.at(k - 1) is not other.at(k)):
            checks.append((other.at(k - 1), own))  # else the same check as the whole step's
        if later is not None:
            checks.append((other.tracks[k + 1], later))
        if checks:
            t_min = min(t for _, t in checks)
            found.append((other.box(t_min, k + 1), t_min, checks))
    return found


def _clear(mine: tuple[Waypoint, ...], checks: list[_Checks], waiting: list[Waypoint], sep: float, k: int,
           own: float | None) -> bool:
    """Whether the robot's trajectory after step k (`mine`, its skill begun at `own`) passes the step's
    `checks` (`_step_checks`); in step 1 its skill is offered only clear of the robots not yet planned
    (`waiting`), who rest at their starts. A planned robot whose check fails is asked first next time (the
    robot's other skills of the step often fail the same way)."""
    track = _Track(mine, boxed=False)
    sep2 = sep * sep
    for n, ((bx0, by0, bx1, by1), t_min, against) in enumerate(checks):
        ax0, ay0, ax1, ay1 = track.tail_box(t_min)  # every check's positions lie in the two boxes
        dx, dy = max(bx0 - ax1, ax0 - bx1, 0.0), max(by0 - ay1, ay0 - by1, 0.0)
        if dx * dx + dy * dy >= sep2:
            continue
        for traj, t_from in against:
            if _violates(track, traj, sep, t_from):
                checks.insert(0, checks.pop(n))
                return False
    if k == 1 and own is not None:
        return not any(_violates(track, _Track((start,)), sep, 0.0) for start in waiting)
    return True


def _violates(a: _Track, b: _Track, limit: float, t_from: float) -> bool:
    """Whether the two come closer than `limit` from t_from on: `first_separation_violation(a, b, limit,
X
    moving_disks_min_distance, inlined: this is the search's innermost loop), the waypoints before t_from
    skipped by bisection and each track's segment followed forward (a route's times strictly increase)."""
    ta, tb = a.times, b.times
    end = max(ta[-1], tb[-1])
    ia, ib = bisect.bisect_right(ta, t_from), bisect.bisect_right(tb, t_from)
    cuts = {t_from, max(t_from, end)}
    cuts.update(ta[ia:bisect.bisect_left(ta, end)])
    cuts.update(tb[ib:bisect.bisect_left(tb, end)])
    times = sorted(cuts)
    ia, ib = max(ia - 1, 0), max(ib - 1, 0)  # the segments t_from falls in
    bound = limit - 1e-9
    ax0 = ay0 = bx0 = by0 = 0.0
    for n, t in enumerate(times if len(times) > 1 else times * 2):
        ax, ay, ia = _followed(a, t, ia)
        bx, by, ib = _followed(b, t, ib)
        if n:
            dx0, dy0 = ax0 - bx0, ay0 - by0
            vx, vy = (ax - bx) - dx0, (ay - by) - dy0
            vv = vx * vx + vy * vy
            s = 0.0 if vv == 0.0 else min(1.0, max(0.0, -(dx0 * vx + dy0 * vy) / vv))
            if math.hypot(dx0 + s * vx, dy0 + s * vy) < bound:
                return True
        ax0, ay0, bx0, by0 = ax, ay, bx, by
    return False


def _followed(track: _Track, t: float, i: int) -> tuple[float, float, int]:
    """Where the track is at time t (csp.geometry.position_at's arithmetic) and the segment it is on, searched
    forward from segment i (t never earlier than segment i's start)."""
    times, traj = track.times, track.traj
    if t <= times[0]:
        return traj[0][0], traj[0][1], i
    if t >= times[-1]:
        return traj[-1][0], traj[-1][1], i
    while times[i + 1] <= t:
        i += 1
    p, q = traj[i], traj[i + 1]
    s = (t - p[2]) / (q[2] - p[2])
    return p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]), i


def _tail_box(traj: tuple[Waypoint, ...], t_from: float) -> tuple[float, float, float, float]:
    """The box around the waypoints from the last one before t_from to the end (time runs forward)."""
    x0 = x1 = traj[-1][0]
    y0 = y1 = traj[-1][1]
    for x, y, t in reversed(traj[:-1]):
        x0, x1, y0, y1 = min(x0, x), max(x1, x), min(y0, y), max(y1, y)
        if t < t_from:
            break
    return x0, y0, x1, y1


def _rests_clear(mine: Stepped, others: list[_Planned], sep: float) -> bool:
    """Resting at its goal, the robot keeps `sep` from every step a planned robot takes after its last."""
    track = _Track(mine[-1], boxed=False)
    for other in others:
        for j in range(len(mine), len(other.tracks)):
            start = other.moved(j)
            if start is not None and _violates(track, other.tracks[j], sep, start):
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


class PlanSearch(BaseModel):
    """What the coordinated plan search of one instance did: its plan's length (None: none found), its effort."""

    steps: int | None = Field(description="joint steps of the plan found, None when none was")
    routes: int = Field(description="robot routes searched")
    orders: int = Field(description="robot orders tried")
    max_steps: int = Field(description="the step limit the plan was searched under")


def coordinated(task: StepwiseTask[Any], instance: MotionInstance, estimate: Heuristic,
                max_steps: int) -> list[list[Action]] | None:
    """Joint steps that take every robot to its goal, checked step by step, or None when none was found."""
    return _search(task, instance, estimate, max_steps)[0]


def _search(task: StepwiseTask[Any], instance: MotionInstance, estimate: Heuristic,
            max_steps: int) -> tuple[list[list[Action]] | None, PlanSearch]:
    """The coordinated plan (None when none was found) and what the search did.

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
    library: dict[tuple[str, float, float], list[_Move]] = {}
    order, tried = _first_order(instance, heuristic), set[tuple[str, ...]]()
    searched = 0
    shuffled = random.Random(instance.id)  # a fixed sequence per instance, so a run repeats

    def effort(steps: list[list[Action]] | None) -> tuple[list[list[Action]] | None, PlanSearch]:
        return steps, PlanSearch(steps=None if steps is None else len(steps), routes=searched, orders=len(tried),
                                 max_steps=max_steps)

    while len(tried) < MAX_ORDERS and searched < MAX_ROUTES:
        if tuple(order) in tried:
            order = shuffled.sample(order, len(order))
            continue
        tried.add(tuple(order))
        routes: dict[str, Stepped] = {}
        for robot in order:
            waiting: list[Waypoint] = [(instance.robots[r].start[0], instance.robots[r].start[1], 0.0)
                                       for r in order if r != robot and r not in routes]
            route = _route(instance, robot, routes, waiting, max_steps, heuristic, library)
            searched += 1
            if route is None:
                order = [robot, *(r for r in order if r != robot)]
                break
            routes[robot] = route
        else:
            steps = _steps(task, instance, routes, order)
            if steps is not None and len(steps) <= max_steps:
                return effort(steps)
            order = order[1:] + order[:1]
    return effort(None)


_PLANS: dict[tuple[int, int], tuple[Any, MotionInstance, list[list[Action]] | None, PlanSearch]] = {}
_LOCK = threading.Lock()


def plan_for(task: StepwiseTask[Any], instance: MotionInstance, heuristic: Heuristic,
             max_steps: int) -> list[list[Action]] | None:
    """The instance's coordinated plan, searched on its first request and kept (task and instance held with it)."""
    key = (id(task), id(instance))
    with _LOCK:
        kept = _PLANS.get(key)
    if kept is not None and kept[0] is task and kept[1] is instance:
        return kept[2]
    steps, search = _search(task, instance, heuristic, max_steps)
    with _LOCK:
        _PLANS[key] = (task, instance, steps, search)
        while len(_PLANS) > 256:
            _PLANS.pop(next(iter(_PLANS)))
    return steps


def search_of(task_name: str, instance: MotionInstance) -> PlanSearch | None:
    """What the kept search of the instance did (None when it was not searched in this process, or was dropped)."""
    with _LOCK:
        kept = list(_PLANS.values())
    found = [k[3] for k in kept if k[1] is instance] or \
        [k[3] for k in kept if k[1].id == instance.id and getattr(k[0], "name", None) == task_name]
    return found[-1] if found else None


class LibraryBound(BaseModel):
    """A robot's fewest moves and least travel time over its skill library to its goal, the others ignored:
    lower bounds for any step-wise run (every move it makes is a library move from where it stands)."""

    robot: str
    moves: int | None = Field(description="fewest library moves into the goal; None: the library never reaches it")
    seconds: float | None = Field(description="least travel time over library moves into the goal")


def library_bounds(instance: MotionInstance) -> list[LibraryBound]:
    """Each robot's `LibraryBound`: breadth-first (moves) and Dijkstra (seconds) over its library's points,
    each point's moves the ones the static rules allow there (workspace and obstacles)."""
    workspace, obstacles = tuple(instance.workspace), skills._obstacles(instance)
    found = []
    for robot, spec in instance.robots.items():
        def moves_from(p: tuple[float, float], spec: Any = spec) -> list[tuple[float, float]]:
            return [s.to for s, ok in skills._static_moves(workspace, obstacles, spec.radius, instance.clearance,
                                                           tuple(spec.goal), p) if ok and s.to is not None]

        start = (spec.start[0], spec.start[1])
        best: dict[tuple[float, float], float] = {start: 0.0}
        frontier: list[tuple[float, tuple[float, float]]] = [(0.0, start)]
        fewest: int | None = None
        fastest: float | None = None
        while frontier:  # Dijkstra by travel time
            t, p = heapq.heappop(frontier)
            if t > best.get(p, math.inf):
                continue
            if rect_distance(p, spec.goal) <= GEOM_TOL:
                fastest = t if fastest is None else min(fastest, t)
                continue
            for q in moves_from(p):
                tq = t + max(math.dist(q, p) / instance.v_max, 1e-6)
                if tq < best.get(q, math.inf):
                    best[q] = tq
                    heapq.heappush(frontier, (tq, q))
        layer, seen, depth = [start], {start}, 0  # breadth-first by moves
        while layer and fewest is None:
            if any(rect_distance(p, spec.goal) <= GEOM_TOL for p in layer):
                fewest = depth
                break
            nxt = []
            for p in layer:
                for q in moves_from(p):
                    if q not in seen:
                        seen.add(q)
                        nxt.append(q)
            layer, depth = nxt, depth + 1
        found.append(LibraryBound(robot=robot, moves=fewest, seconds=fastest))
    return found
