"""The oracle's answers for the step-wise roles (SayCan's RankActions, HMAS-2's ProposeStep and ReviewStep).

Each responder gets the predictor's inputs. The oracle rebuilds the state by replaying the `history`
input (csp.episode's text) through the task's incremental interface and ranks the candidates it is
sent by its own rule; it never changes what the methods offer. The rule, by the hint the task gives for the
instance (`StepwiseTask.ranking_hint`; lower key first; illegal candidates always last):

* `FollowReference`, the default (`reference prefix`): while the executed steps are a prefix of the reference plan
  (`task.plan_steps` of the stored reference) its next action, or `end step` once that step is
  complete, comes first; the rest (and everything off the reference) by one-step lookahead: the
  candidate reaching no state seen before with the lowest `distance_to_goal`.
* `ReferenceOrder` (Shape Formation; `reference order`): the library's places are not the reference's,
  so the reference gives the order and the target: candidates for the box earliest in the reference
  order that can be placed now come first, nearest the reference's place for that box first
  (the spacing rule then keeps that box's phase for its shape). Without a reference the family
  hints `FollowReference`, which is then lookahead.
* `TimedPaths` (the path tasks; `coordinated plan`, then `cost to go`): while the executed steps
  follow the oracle's coordinated plan over the skill library (csp.oracle.coordination: searched
  on the instance's first request, trusted only once it has passed the task's own step checks),
  its next action comes first, as the reference's does on discrete tasks. Without a plan, or off
  it: the library does not hold the reference's waypoints, so the oracle scores a move by the
  detour it costs, travel time + the shortest static path from its target to the goal (the
  oracle's own visibility graph, obstacles inflated by radius + clearance) - that path from the
  robot's position; moves that shorten the path come first (least detour, then most progress),
  then `end step`, then waits, then moves that do not progress.

Proposals (HMAS-2) are the reference's (or the coordinated plan's) next step when it is all
offered and legal, else a step built from the rule one robot at a time until `end step` ranks
first. Reviews agree with every legal step and object to an illegal one.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Protocol

from csp.episode import END_STEP, read_history, try_step
from csp.geometry import VisibilityGraph
from csp.geometry.visibility import rect_distance
from csp.oracle.coordination import plan_for
from csp.oracle.registry import responds_to
from csp.oracle.replays import replayed, state_key
from csp.signatures import ProposeStep, RankActions, ReviewStep
from csp.tasks.base import Action, Instance, RankingHint, ReferenceOrder, ReplayableTask, StepwiseTask
from csp.tasks.motion_rules import MotionInstance
from csp.tasks.motion_task import TimedPaths

AGREE = "I Agree"
_EPS = 1e-6


class SteppedTask(StepwiseTask[Any], Protocol):
    """A task the step-wise roles ask about: its incremental interface and the core parts the rules read."""

    @property
    def name(self) -> str: ...

    @property
    def multi_robot(self) -> bool: ...

    def parse(self, text: str) -> Any: ...


class _Situation:
    """Where a request stands: the state, the states passed, the executed and partial steps, the legal actions,
    and the task's ranking hint for the instance."""

    def __init__(self, task: SteppedTask, instance: Instance, history: str):
        done_texts, partial_texts = read_history(history)
        known = replayed(task, instance, done_texts)
        if known is None:
            raise ValueError("the history does not replay through the task's incremental interface")
        self.state, self.seen, self.legal = known.state, known.seen, known.legal
        self.done = [list(step) for step in known.done]
        self.partial = [self.legal[t] for t in partial_texts if t in self.legal]
        self.partial_state: tuple[list[str], Any] | None = None  # the partial's texts and its state (motion)
        self.hint: RankingHint = task.ranking_hint(instance)


@responds_to(RankActions)
def rank_actions(task: SteppedTask, instance: Instance, *, history: str, candidates: list[str], **_: Any) -> dict[str, Any]:
    """SayCan's ranking of the candidates it offers."""
    situation = _Situation(task, instance, history)
    return {"ranking": rank(task, instance, situation, [str(c) for c in candidates])}


@responds_to(ProposeStep)
def propose_step(task: SteppedTask, instance: Instance, *, history: str, legal_actions: str, **_: Any) -> dict[str, Any]:
    """HMAS-2's central planner: the next joint step from the legal actions listed."""
    situation = _Situation(task, instance, history)
    # The listing as the chat adapter shows it, without the whitespace around a field.
    legal = [line for line in legal_actions.strip().splitlines() if line.strip()]
    return {"step": propose(task, instance, situation, legal)}


@responds_to(ReviewStep)
def review_step(task: SteppedTask, instance: Instance, *, history: str, proposed_step: list[str], **_: Any) -> dict[str, Any]:
    """HMAS-2's robot: agree with a legal step, object to an illegal one."""
    situation = _Situation(task, instance, history)
    return {"reply": review(task, instance, situation, [str(t) for t in proposed_step])}


def planned_next(task: SteppedTask, instance: Instance, situation: _Situation) -> list[Action] | None:
    """The step the oracle follows next: on a path instance its coordinated plan's, on a discrete task the
    reference's, while the executed steps follow that plan; None elsewhere and off the plan."""
    match situation.hint:
        case TimedPaths(scene=scene):
            steps = plan_for(task, scene, lambda robot, p: _path_length(scene, robot, p) / scene.v_max,
                             task.step_limit)
            return None if steps is None else _next_of(steps, situation)
        case ReferenceOrder():
            return None
    return reference_next(task, instance, situation)


def reference_next(task: SteppedTask, instance: Instance, situation: _Situation) -> list[Action] | None:
    """The reference plan's next step while the executed steps follow it, else None."""
    if instance.reference is None:
        return None
    if not isinstance(task, ReplayableTask):
        return None
    try:
        steps = task.plan_steps(instance, task.parse(instance.reference.answer))
    except (NotImplementedError, AttributeError, TypeError):
        return None
    return _next_of(steps, situation)


def _next_of(steps: list[list[Action]], situation: _Situation) -> list[Action] | None:
    """The plan's next step while the executed steps are its prefix, else None."""
    k = len(situation.done)
    if k >= len(steps):
        return None
    for executed, planned in zip(situation.done, steps[:k], strict=True):
        if sorted(a.text for a in executed) != sorted(a.text for a in planned):
            return None
    return steps[k]


# -- the rules ---------------------------------------------------------------------------------
Key = tuple[float, ...]
_ILLEGAL: Key = (9.0,)


def _after(task: SteppedTask, instance: Instance, situation: _Situation, legal: dict[str, Action], text: str) -> Any | None:
    """The state after the partial step plus candidate `text` (`end step`: the partial alone), None if illegal."""
    if text == END_STEP:
        actions = list(situation.partial)
    elif text in legal:
        actions = [*situation.partial, legal[text]]
    else:
        return None
    partial = _partial_state(task, instance, situation) if text != END_STEP and situation.partial else None
    if partial is not None:
        # A motion step is legal exactly when its partial is and the candidate is from the partial's state:
        # a pair with the candidate's robot is checked from where either moved, and before the candidate's
        # robot moves it is where the partial's check saw it. Checked once for the partial, not per candidate.
        if legal[text].robot in {a.robot for a in situation.partial}:
            return None
        after, error = try_step(task, instance, partial, [legal[text]])
        return None if error is not None else after
    after, error = try_step(task, instance, situation.state, actions)
    return None if error is not None else after


def _partial_state(task: SteppedTask, instance: Instance, situation: _Situation) -> Any | None:
    """On a motion instance, the state after the partial step when it is legal (None otherwise, and elsewhere)."""
    if not isinstance(situation.hint, TimedPaths):
        return None
    if situation.partial_state is None or situation.partial_state[0] != [a.text for a in situation.partial]:
        after, error = try_step(task, instance, situation.state, list(situation.partial))
        situation.partial_state = ([a.text for a in situation.partial], None if error is not None else after)
    return situation.partial_state[1]


def _lookahead(task: SteppedTask, instance: Instance, situation: _Situation) -> Callable[[str, Any], Key]:
    """Unseen states first, then lower `distance_to_goal`."""
    def key(_text: str, after: Any) -> Key:
        return (0.0, float(state_key(after) in situation.seen), task.distance_to_goal(instance, after))
    return key


def _reference_order(task: SteppedTask, instance: Instance, situation: _Situation,
                     hint: ReferenceOrder) -> Callable[[str, Any], Key]:
    """The reference's order of what a candidate moves, then nearness to the reference's place (`ReferenceOrder`)."""
    fallback = _lookahead(task, instance, situation)

    def key(text: str, after: Any) -> Key:
        if text == END_STEP:
            return (1.0, 0.0, 0.0)
        position = hint.position(situation.legal[text])  # a candidate judged here is legal
        if position is None:
            return (0.5, *fallback(text, after)[1:])
        order, distance = position
        return (0.0, float(order), distance)
    return key


def _cost_to_go(task: SteppedTask, instance: MotionInstance, situation: _Situation) -> Callable[[str, Any], Key]:
    """Path tasks: detour and progress against the oracle's own static shortest paths (see the module docstring)."""
    here = task.apply_step(instance, situation.state, situation.partial) if situation.partial else situation.state

    def key(text: str, after: Any) -> Key:
        if text == END_STEP:
            return (1.0, 0.0, 0.0)
        moved = [r for r in after if len(after[r]) != len(here[r])]
        if not moved:
            return (3.0, 0.0, 0.0)
        robot = moved[0]
        x0, y0, t0 = here[robot][-1]
        x1, y1, t1 = after[robot][-1]
        if (x0, y0) == (x1, y1):
            return (2.0, 0.0, 0.0)  # a wait
        before, later = _path_length(instance, robot, (x0, y0)), _path_length(instance, robot, (x1, y1))
        progress = before - later
        if not math.isfinite(later) or progress <= _EPS:
            return (3.0, -progress if math.isfinite(progress) else 0.0, 0.0)
        detour = (t1 - t0) + (later - before) / instance.v_max
        return (0.0, round(detour, 6), -progress)
    return key


_GRAPHS: dict[tuple[str, float], VisibilityGraph] = {}
_LENGTHS: dict[tuple[str, float, str, tuple[float, float]], float] = {}


def _path_length(instance: MotionInstance, robot: str, p: tuple[float, float]) -> float:
    """The shortest static path length from p into the robot's goal (inf when there is none)."""
    spec = instance.robots[robot]
    if rect_distance(p, spec.goal) <= _EPS:
        return 0.0
    margin = spec.radius + instance.clearance + 1e-3
    scene = repr((instance.workspace, instance.obstacles))
    cache = (scene, margin, repr(spec.goal), (round(p[0], 6), round(p[1], 6)))
    if cache not in _LENGTHS:
        graph_key = (scene, margin)
        if graph_key not in _GRAPHS:
            polys = [[(x, y) for x, y in poly] for poly in instance.obstacles.values()]
            _GRAPHS[graph_key] = VisibilityGraph(polys, margin, instance.workspace, outer=True)
        found = _GRAPHS[graph_key].shortest_path_to_rect(p, spec.goal)
        _LENGTHS[cache] = found[0] if found is not None else math.inf
    return _LENGTHS[cache]


def _rule(task: SteppedTask, instance: Instance, situation: _Situation) -> Callable[[str, Any], Key]:
    """The ranking key the task's hint for the instance names (the module docstring)."""
    match situation.hint:
        case TimedPaths(scene=scene):
            return _cost_to_go(task, scene, situation)
        case ReferenceOrder() as hint:
            return _reference_order(task, instance, situation, hint)
    return _lookahead(task, instance, situation)


# -- the roles ---------------------------------------------------------------------------------
def rank(task: SteppedTask, instance: Instance, situation: _Situation, candidates: list[str]) -> list[int]:
    """Candidate indices best first by the task's rule (the module docstring)."""
    legal = situation.legal
    key = _rule(task, instance, situation)

    def ordered(i: int) -> tuple[Key, int]:
        after = _after(task, instance, situation, legal, candidates[i])
        return (_ILLEGAL if after is None else key(candidates[i], after)), i

    order = sorted(range(len(candidates)), key=ordered)
    planned = planned_next(task, instance, situation)
    if planned is not None:
        wanted = [a.text for a in planned if a.text not in {p.text for p in situation.partial}]
        if not wanted:
            wanted = [END_STEP]
        first = [i for i in order if candidates[i] == wanted[0]] or [i for i in order if candidates[i] in wanted]
        if first:
            order = first[:1] + [i for i in order if i != first[0]]
    return order


def propose(task: SteppedTask, instance: Instance, situation: _Situation, legal_texts: list[str]) -> list[str]:
    """The reference's next step when it is all offered and legal, else a step built by `rank`."""
    legal = situation.legal
    planned = planned_next(task, instance, situation)
    if planned is not None and all(a.text in legal and a.text in legal_texts for a in planned):
        if try_step(task, instance, situation.state, [legal[a.text] for a in planned])[1] is None:
            return [a.text for a in planned]
    offered = [t for t in legal_texts if t in legal]
    situation.partial = []
    while True:
        busy = {a.robot for a in situation.partial}
        options = [t for t in offered if legal[t].robot not in busy]
        if situation.partial:
            options.append(END_STEP)
        if not options:
            break
        best = options[rank(task, instance, situation, options)[0]]
        if best == END_STEP or _after(task, instance, situation, legal, best) is None:
            break
        situation.partial.append(legal[best])
        if not task.multi_robot:
            break
    return [a.text for a in situation.partial] or offered[:1]


def review(task: SteppedTask, instance: Instance, situation: _Situation, proposed: list[str]) -> str:
    """`I Agree` for a legal step, else the rule it breaks."""
    legal = situation.legal
    unknown = [t for t in proposed if t not in legal]
    if unknown:
        return f"I object: {unknown[0]!r} is not a legal action."
    _, error = try_step(task, instance, situation.state, [legal[t] for t in proposed])
    return AGREE if error is None else f"I object: {error.message}"

