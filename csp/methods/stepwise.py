"""What the step-wise baselines (SayCan, HMAS-2) share: one episode loop over the task's incremental interface.

Candidates come only from the task: `legal_actions` in the current state (discrete tasks: the
simulator's legal actions; motion tasks: the geometry-only skill library of
csp.motion.skills; Shape Formation: the even placements of csp.tasks.shape_formation.slots). No
method here reads a stored reference, a solver or a bound.

The history the methods show is csp.episode's text, which the oracle reads back to replay it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from csp.episode import history_text, try_step
from csp.methods.result import MethodResult, Transcript
from csp.tasks.base import Action, Instance, StepwiseTask, Task


def incremental(task: Task) -> StepwiseTask[Any]:
    """The task's incremental interface, which the step-wise methods plan through."""
    if not isinstance(task, StepwiseTask):
        raise TypeError(f"{task.name} has no incremental interface to plan through one step at a time")
    return task


def step_limit(task: Task, max_steps: int | dict[str, int] | None) -> int:
    """The step limit for this task: the config's one number, or its table's entry for the task (else the
    table's `default`), else the task's own `step_limit`."""
    if isinstance(max_steps, int):
        return max_steps
    limits = dict(max_steps or {})
    return int(limits.get(task.name, limits.get("default", incremental(task).step_limit)))


def finish(task: Task, instance: Instance, steps: list[list[Action]], trace: Transcript, *,
           stop_reason: str) -> MethodResult:
    """The result of a step-wise method: the plan assembled from the executed steps."""
    answer = incremental(task).assemble(instance, steps)
    text = f"{history_text(steps)}\n<<<{answer}>>>"
    return MethodResult(answer=answer, response_text=text, trace=trace, program_output=None, rounds=len(steps),
                        stop_reason=stop_reason)


NextStep = Callable[[Any, list[list[Action]], int], list[Action] | None]


def episode(task: Task, instance: Instance, max_steps: int, next_step: NextStep, trace: Transcript, *,
            no_step: str) -> MethodResult:
    """Execute `next_step(state, steps, step_no)` until the goal, an empty step (stop reason `no_step`)
    or `max_steps` steps; the result of `finish`."""
    stepper = incremental(task)
    state = stepper.initial_state(instance)
    steps: list[list[Action]] = []
    stop = "step_limit"
    for step_no in range(max_steps):
        if stepper.is_goal(instance, state):
            stop = "goal"
            break
        step = next_step(state, steps, step_no)
        if not step:
            stop = no_step
            break
        state, error = try_step(stepper, instance, state, step)
        if error is not None:  # cannot happen: both methods check their steps with apply_step first
            raise RuntimeError(f"a step-wise method built an illegal step: {error.message}")
        steps.append(step)
    else:
        if stepper.is_goal(instance, state):
            stop = "goal"
    return finish(task, instance, steps, trace, stop_reason=stop)
