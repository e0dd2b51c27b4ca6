"""The oracle's answers for the step-wise roles (SayCan's RankActions, HMAS-2's ProposeStep and ReviewStep).

The oracle rebuilds the state by replaying the request's history through the task's incremental
interface, then follows the reference plan (`task.plan_steps` of the stored reference) while the
executed steps are its prefix and its next actions are offered. Otherwise (the reference left
the candidates, or the task cannot replay a plan) it falls back to a one-step lookahead: the
legal action with the lowest `distance_to_goal` that reaches no state seen before. Reviews agree
with every legal step and object to an illegal one.
"""

from __future__ import annotations

import pickle
from typing import Any

from csp.methods.saycan import END_STEP
from csp.methods.stepwise import by_text, read_history, replay, try_step
from csp.tasks.base import Action, Instance, Task
from csp.tasks.parsing import first_json_value

AGREE = "I Agree"


class _Situation:
    """Where a request stands: the state, the states passed, the executed and partial steps."""

    def __init__(self, task: Task, instance: Instance, history: str):
        done_texts, partial_texts = read_history(history)
        replayed = replay(task, instance, done_texts)
        if replayed is None:
            raise ValueError("the history does not replay through the task's incremental interface")
        self.state, self.done = replayed
        self.seen = {_key(task.initial_state(instance))}
        state = task.initial_state(instance)
        for step in self.done:
            state = task.apply_step(instance, state, step)
            self.seen.add(_key(state))
        legal = by_text(task.legal_actions(instance, self.state))
        self.partial = [legal[t] for t in partial_texts if t in legal]


def answer(task: Task, instance: Instance, fields: list[str], last: str) -> dict[str, Any]:
    """Output field values for one step-wise request."""
    from csp.oracle import OracleError, _field_value

    situation = _Situation(task, instance, _field_value(last, "history"))
    if "ranking" in fields:
        return {"ranking": rank(task, instance, situation, [str(c) for c in _list(_field_value(last, "candidates"))])}
    if "step" in fields:
        legal = [line for line in _field_value(last, "legal_actions").splitlines() if line.strip()]
        return {"step": propose(task, instance, situation, legal)}
    if "reply" in fields:
        return {"reply": review(task, instance, situation, [str(t) for t in _list(_field_value(last, "proposed_step"))])}
    raise OracleError(f"the oracle does not know the role with output fields {fields}")


def reference_next(task: Task, instance: Instance, situation: _Situation) -> list[Action] | None:
    """The reference plan's next step while the executed steps follow it, else None."""
    if instance.reference is None:
        return None
    try:
        steps = task.plan_steps(instance, task.parse(instance.reference.answer))
    except (NotImplementedError, AttributeError, TypeError):
        return None
    k = len(situation.done)
    if k >= len(steps):
        return None
    for executed, planned in zip(situation.done, steps[:k], strict=True):
        if sorted(a.text for a in executed) != sorted(a.text for a in planned):
            return None
    return steps[k]


def rank(task: Task, instance: Instance, situation: _Situation, candidates: list[str]) -> list[int]:
    """Candidate indices best first: the reference's next action (or `end step` once its step is
    complete), then the rest by one-step lookahead."""
    base = situation.state
    partial = situation.partial
    legal = by_text(task.legal_actions(instance, base))

    def lookahead(i: int) -> tuple[int, int, float, int]:
        text = candidates[i]
        if text == END_STEP:
            after, error = try_step(task, instance, base, partial)
        elif text in legal:
            after, error = try_step(task, instance, base, [*partial, legal[text]])
        else:
            return (1, 1, 0.0, i)
        if error is not None:
            return (1, 1, 0.0, i)
        return (0, int(_key(after) in situation.seen), task.distance_to_goal(instance, after), i)

    order = sorted(range(len(candidates)), key=lookahead)
    planned = reference_next(task, instance, situation)
    if planned is not None:
        wanted = [a.text for a in planned if a.text not in {p.text for p in partial}]
        if not wanted:
            wanted = [END_STEP]
        first = [i for i in order if candidates[i] == wanted[0]] or [i for i in order if candidates[i] in wanted]
        if first:
            order = first[:1] + [i for i in order if i != first[0]]
    return order


def propose(task: Task, instance: Instance, situation: _Situation, legal_texts: list[str]) -> list[str]:
    """The reference's next step when it is all legal, else a greedy lookahead step."""
    legal = by_text(task.legal_actions(instance, situation.state))
    planned = reference_next(task, instance, situation)
    if planned is not None and all(a.text in legal and a.text in legal_texts for a in planned):
        if try_step(task, instance, situation.state, [legal[a.text] for a in planned])[1] is None:
            return [a.text for a in planned]
    return [a.text for a in _greedy_step(task, instance, situation, [legal[t] for t in legal_texts if t in legal])]


def _greedy_step(task: Task, instance: Instance, situation: _Situation, options: list[Action]) -> list[Action]:
    """Actions added one robot at a time while each lowers `distance_to_goal` (the first one always)."""
    step: list[Action] = []
    current = task.distance_to_goal(instance, situation.state)
    while True:
        best: tuple[tuple[int, float, int], Action] | None = None
        for i, action in enumerate(options):
            if any(a.robot == action.robot for a in step):
                continue
            after, error = try_step(task, instance, situation.state, [*step, action])
            if error is not None:
                continue
            key = (int(_key(after) in situation.seen), task.distance_to_goal(instance, after), i)
            if best is None or key < best[0]:
                best = (key, action)
        if best is None or (step and best[0][1] >= current - 1e-9):
            return step or ([options[0]] if options else [])
        step.append(best[1])
        current = best[0][1]
        if not task.multi_robot:
            return step


def review(task: Task, instance: Instance, situation: _Situation, proposed: list[str]) -> str:
    """`I Agree` for a legal step, else the rule it breaks."""
    legal = by_text(task.legal_actions(instance, situation.state))
    unknown = [t for t in proposed if t not in legal]
    if unknown:
        return f"I object: {unknown[0]!r} is not a legal action."
    _, error = try_step(task, instance, situation.state, [legal[t] for t in proposed])
    return AGREE if error is None else f"I object: {error.message}"


def _list(text: str) -> list[Any]:
    """The first JSON list in a field (the adapter's closing instructions may follow it)."""
    try:
        value = first_json_value(text)
    except ValueError:
        return []
    return value if isinstance(value, list) else []


def _key(state: Any) -> bytes:
    return pickle.dumps(state)
