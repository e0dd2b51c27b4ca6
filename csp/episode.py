"""The step-wise episode's text protocol, shared by the step-wise methods and the oracle that answers them.

A history text has one line per executed joint step, `step k: action | action`, and a line
`step k (so far): ...` for a step being built; `end step` is the pseudo-action that closes a joint
step. Steps are replayed through the task's incremental interface by their actions' texts.
"""

from __future__ import annotations

from typing import Any

from csp.tasks.base import Action, IllegalAction, Instance, StepwiseTask

END_STEP = "end step"
STEP_SEP = " | "


def history_text(steps: list[list[Action]], partial: list[Action] | None = None) -> str:
    """The executed steps (and the step being built), one line each; `(none)` before the first."""
    lines = [f"step {k + 1}: " + STEP_SEP.join(a.text for a in step) for k, step in enumerate(steps)]
    if partial:
        lines.append(f"step {len(steps) + 1} (so far): " + STEP_SEP.join(a.text for a in partial))
    return "\n".join(lines) or "(none)"


def read_history(text: str) -> tuple[list[list[str]], list[str]]:
    """The action texts of `history_text` back: executed steps and the step being built."""
    steps: list[list[str]] = []
    partial: list[str] = []
    for line in text.splitlines():
        head, sep, body = line.strip().partition(": ")
        if not sep or not head.startswith("step "):
            continue
        texts = [t for t in body.split(STEP_SEP) if t]
        if head.endswith("(so far)"):
            partial = texts
        else:
            steps.append(texts)
    return steps, partial


def by_text(actions: list[Action]) -> dict[str, Action]:
    """Legal actions keyed by their text (the first of equal texts wins)."""
    out: dict[str, Action] = {}
    for a in actions:
        out.setdefault(a.text, a)
    return out


def try_step(task: StepwiseTask[Any], instance: Instance, state: Any, actions: list[Action]) -> tuple[Any, IllegalAction | None]:
    """The state after `actions`, or the unchanged state and why the step is illegal."""
    try:
        return task.apply_step(instance, state, actions), None
    except IllegalAction as exc:
        return state, exc


def replay(task: StepwiseTask[Any], instance: Instance, steps: list[list[str]]) -> tuple[Any, list[list[Action]]] | None:
    """The state after executing steps given as action texts, or None if a text is not legal there."""
    state = task.initial_state(instance)
    done: list[list[Action]] = []
    for texts in steps:
        executed = execute_texts(task, instance, state, by_text(task.legal_actions(instance, state)), texts)
        if executed is None:
            return None
        state, actions = executed
        done.append(actions)
    return state, done


def execute_texts(task: StepwiseTask[Any], instance: Instance, state: Any, legal: dict[str, Action],
                  texts: list[str]) -> tuple[Any, list[Action]] | None:
    """One step given as action texts, executed from `state` whose legal actions (by text) are `legal`:
    the state after it and its actions, or None if a text is not legal there or the step is illegal."""
    if any(t not in legal for t in texts):
        return None
    actions = [legal[t] for t in texts]
    after, error = try_step(task, instance, state, actions)
    return None if error is not None else (after, actions)
