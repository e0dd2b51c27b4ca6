"""What the step-wise baselines (SayCan, HMAS-2) share: one episode loop over the task's incremental interface.

Candidates come only from the task: `legal_actions` in the current state (discrete tasks: the
simulator's legal actions; motion tasks: the geometry-only skill library of
csp.motion.skills; Shape Formation: the even placements of csp.tasks.shape_formation.slots). No
method here reads a stored reference, a solver or a bound.

The history text has one line per executed joint step, `step k: action | action`, and a line
`step k (so far): ...` for a step being built; the oracle reads these lines back to replay them.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from csp.methods.base import StepRecord, prediction
from csp.tasks.base import Action, IllegalAction, Instance, Task

STEP_SEP = " | "


def step_limit(task: Task, max_steps: int | dict[str, int]) -> int:
    """The step limit for this task: one number, or a per-task table with a `default`."""
    if isinstance(max_steps, int):
        return max_steps
    limits = dict(max_steps)
    return int(limits.get(task.name, limits.get("default", 50)))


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


def try_step(task: Task, instance: Instance, state: Any, actions: list[Action]) -> tuple[Any, IllegalAction | None]:
    """The state after `actions`, or the unchanged state and why the step is illegal."""
    try:
        return task.apply_step(instance, state, actions), None
    except IllegalAction as exc:
        return state, exc


def replay(task: Task, instance: Instance, steps: list[list[str]]) -> tuple[Any, list[list[Action]]] | None:
    """The state after executing steps given as action texts, or None if a text is not legal there."""
    state = task.initial_state(instance)
    done: list[list[Action]] = []
    for texts in steps:
        legal = by_text(task.legal_actions(instance, state))
        if any(t not in legal for t in texts):
            return None
        actions = [legal[t] for t in texts]
        state, error = try_step(task, instance, state, actions)
        if error is not None:
            return None
        done.append(actions)
    return state, done


def finish(task: Task, instance: Instance, steps: list[list[Action]], trace: list[StepRecord], *,
           stop_reason: str) -> Any:
    """The prediction of a step-wise method: the plan assembled from the executed steps."""
    answer = task.assemble(instance, steps)
    text = f"{history_text(steps)}\n<<<{answer}>>>"
    return prediction(answer, text, trace, program_output=None, rounds=len(steps), stop_reason=stop_reason)


NextStep = Callable[[Any, list[list[Action]], int], list[Action] | None]


def episode(task: Task, instance: Instance, max_steps: int, next_step: NextStep, trace: list[StepRecord], *,
            no_step: str) -> Any:
    """Execute `next_step(state, steps, step_no)` until the goal, an empty step (stop reason `no_step`)
    or `max_steps` steps; the prediction of `finish`."""
    state = task.initial_state(instance)
    steps: list[list[Action]] = []
    stop = "step_limit"
    for step_no in range(max_steps):
        if task.is_goal(instance, state):
            stop = "goal"
            break
        step = next_step(state, steps, step_no)
        if not step:
            stop = no_step
            break
        state, error = try_step(task, instance, state, step)
        if error is not None:  # cannot happen: both methods check their steps with apply_step first
            raise RuntimeError(f"a step-wise method built an illegal step: {error.message}")
        steps.append(step)
    else:
        if task.is_goal(instance, state):
            stop = "goal"
    return finish(task, instance, steps, trace, stop_reason=stop)
