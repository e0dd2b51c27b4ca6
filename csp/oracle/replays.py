"""The step-wise oracle's memory of the histories it has replayed, so each request replays only its new step.

A step-wise episode asks the oracle once or more per decision, each time with the whole history; replaying
it from the initial state every time made a request cost as much as the episode so far (most of a top-tier
path episode's time). Here a history extends the longest one already replayed for the same task and
instance by its new steps, through the same incremental interface and the same checks, so the state,
the executed actions, the states passed and the legal actions are exactly those of a replay from scratch.
"""

from __future__ import annotations

import pickle
import threading
from collections import OrderedDict
from typing import Any

from pydantic import BaseModel, ConfigDict

from csp.episode import by_text, execute_texts
from csp.tasks.base import Action, Instance, StepwiseTask

# Replayed histories kept (least recently used dropped first): a few episodes' worth at the run's concurrency.
MAX_KEPT = 512

StepTexts = tuple[tuple[str, ...], ...]


class Replayed(BaseModel):
    """Where a history leads: the state, the executed steps, every state passed and the legal actions there."""

    model_config = ConfigDict(arbitrary_types_allowed=True, frozen=True)

    task: Any  # held so that the ids in the cache key cannot be reused while the entry lives
    instance: Instance
    state: Any
    done: tuple[tuple[Action, ...], ...]
    seen: frozenset[bytes]
    legal: dict[str, Action]


_KEPT: OrderedDict[tuple[int, int, StepTexts], Replayed] = OrderedDict()
_LOCK = threading.Lock()


def state_key(state: Any) -> bytes:
    """A state as the set of states passed holds it."""
    return pickle.dumps(state)


def replayed(task: StepwiseTask[Any], instance: Instance, steps: list[list[str]]) -> Replayed | None:
    """The replay of `steps` (action texts) from the initial state, or None if a text is not legal where it is played."""
    texts: StepTexts = tuple(tuple(step) for step in steps)
    known, start = _longest_known(task, instance, texts)
    if known is None:
        state = task.initial_state(instance)
        known = _keep(task, instance, (), Replayed(
            task=task, instance=instance, state=state, done=(), seen=frozenset({state_key(state)}),
            legal=by_text(task.legal_actions(instance, state))))
    for k in range(start, len(texts)):
        executed = execute_texts(task, instance, known.state, known.legal, list(texts[k]))
        if executed is None:
            return None
        state, actions = executed
        known = _keep(task, instance, texts[:k + 1], Replayed(
            task=task, instance=instance, state=state, done=(*known.done, tuple(actions)),
            seen=known.seen | {state_key(state)}, legal=by_text(task.legal_actions(instance, state))))
    return known


def _longest_known(task: StepwiseTask[Any], instance: Instance, texts: StepTexts) -> tuple[Replayed | None, int]:
    """The longest replayed prefix of `texts` and its length (None, 0 when not even the empty history is kept)."""
    with _LOCK:
        for k in range(len(texts), -1, -1):
            entry = _KEPT.get((id(task), id(instance), texts[:k]))
            if entry is not None and entry.task is task and entry.instance is instance:
                _KEPT.move_to_end((id(task), id(instance), texts[:k]))
                return entry, k
    return None, 0


def _keep(task: StepwiseTask[Any], instance: Instance, texts: StepTexts, entry: Replayed) -> Replayed:
    with _LOCK:
        _KEPT[(id(task), id(instance), texts)] = entry
        _KEPT.move_to_end((id(task), id(instance), texts))
        while len(_KEPT) > MAX_KEPT:
            _KEPT.popitem(last=False)
    return entry
