"""The oracle's successor function and goal test (Thought of Search, AutoToS), computed in the harness.

The reference plan's steps (`plan_steps` of the stored reference; a task without them, one action a
line of the reference answer) become a chain of states 0..n: state k offers the reference's step k
first, then every other action the simulator allows in that state as a one-action step, each to a dead
end (a state with no successors), so the offered steps are sound and complete wherever the plan goes.
The program holds only these literals; nothing of the benchmark is reachable from the sandbox.

What it exercises: the signature, the sandbox run of csp's search around model functions, the probe of
AutoToS and its comparison with the simulator (its walk takes the first offered step: the reference's),
the replay and assembly of the plan found. What it does not: a state representation of its own (off
the reference's path its successor function is incomplete), nor any repair from feedback.
"""

from __future__ import annotations

from typing import Any

from csp.episode import by_text, try_step
from csp.oracle.registry import responds_to
from csp.oracle.roles import fence
from csp.planner_signatures import WriteSearchFunctions
from csp.tasks.base import Action, Instance, ReplayableTask, StepwiseTask


def reference_steps(task: StepwiseTask[Any], instance: Instance) -> list[list[Action]]:
    """The reference plan (stored, else the task's solver's) as steps of the simulator's actions."""
    reference = instance.reference or task.solve(instance)  # type: ignore[attr-defined]  # every task solves
    if isinstance(task, ReplayableTask):
        return task.plan_steps(instance, task.parse(reference.answer))  # type: ignore[attr-defined]  # every task parses
    state, steps = task.initial_state(instance), []
    for line in (ln.strip() for ln in reference.answer.splitlines()):
        if line:
            action = by_text(task.legal_actions(instance, state))[line]
            state = task.apply_step(instance, state, [action])
            steps.append([action])
    return steps


def chain_program(task: StepwiseTask[Any], instance: Instance) -> str:
    """The functions over the chain of reference states (see the module docstring), as program text."""
    offered: list[list[list[str]]] = []
    state = task.initial_state(instance)
    for step in reference_steps(task, instance):
        planned = [a.text for a in step]
        others = [[a.text] for a in task.legal_actions(instance, state)
                  if [a.text] != planned and try_step(task, instance, state, [a])[1] is None]
        offered.append([planned, *others])
        state = task.apply_step(instance, state, step)
    return ("# Oracle functions: the reference plan's steps as a chain of states, computed outside the sandbox.\n"
            f"OFFERED = {offered!r}\n"
            "def initial_state():\n    return 0\n"
            "def successors(state):\n"
            "    if not isinstance(state, int) or state >= len(OFFERED):\n        return []\n"
            "    first, *others = OFFERED[state]\n"
            "    return [(first, state + 1)] + [(step, ('dead end', state, i)) for i, step in enumerate(others)]\n"
            "def is_goal(state):\n    return state == len(OFFERED)\n")


@responds_to(WriteSearchFunctions)
def write_search_functions(task: StepwiseTask[Any], instance: Instance, **_: Any) -> dict[str, Any]:
    """ToS and AutoToS: the chain of reference states."""
    return {"reasoning": "Oracle: states are positions along the reference plan.",
            "program": fence(chain_program(task, instance))}
