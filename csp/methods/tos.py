"""Thought of Search (Katz et al., NeurIPS 2024): the model writes a successor function and a goal test over a state
representation of its own, built from the question; csp's generic search runs them in the sandbox.

The model sees the question and the step-wise protocol's action syntax (the texts of the actions legal in
the initial state; no plan, bound or solver). Breadth-first search, or A* when the model also writes
`heuristic(state)`, runs inside the same sandbox run as the model's code (csp.methods.search), with node
and time limits. The plan found, steps of action texts, is executed by the task's step-wise simulator
and assembled into the task's answer. Reason codes: `goal` (the plan reaches the goal), `no_code`,
`program_error`, `search_exhausted` (the model's space has no goal reachable: incomplete successors or
a wrong goal test), `node_limit`, `time_limit`, `sandbox_<limit>`, `unsound_successors` (the plan takes
a step the simulator rejects), `wrong_goal_test` (the plan is legal but does not reach the task's goal).
"""

from __future__ import annotations

from typing import Any, ClassVar

import dspy
from pydantic import BaseModel, Field

from csp import sandbox
from csp.methods import planning
from csp.methods.base import extract_code
from csp.methods.registry import register_method
from csp.methods.result import MethodResult, PlannerStep, Transcript
from csp.planner_signatures import WriteSearchFunctions
from csp.provenance import Role
from csp.tasks.base import Instance, StepwiseTask, Task


class SearchSettings(BaseModel):
    """The limits of one search run: nodes expanded, search seconds, and the sandbox's limits around it."""

    max_nodes: int = Field(gt=0)
    search_s: float = Field(gt=0)
    config: sandbox.SandboxConfig


def search_plan(task: Task, instance: Instance, code: str | None, limits: SearchSettings, trace: Transcript, *,
                round_no: int, reasoning: str | None) -> tuple[str | None, str, str]:
    """Run csp's search on the model's `code`: (the answer or None, the reason code, the feedback for the model)."""
    stepper: StepwiseTask[Any] = task  # type: ignore[assignment]  # refused before any call when it is not
    step = PlannerStep(round=round_no, phase="search", reasoning=reasoning, program=code, no_code=code is None)
    trace.append(step)
    if code is None:
        step.reason = "no_code"
        step.feedback = "The reply held no Python code block."
        return None, step.reason, step.feedback
    execution = planning.run_with_search(code, f"search(globals(), {limits.max_nodes}, {limits.search_s})",
                                         limits.config)
    step.execution = execution
    outcome = planning.read_outcome(execution.stdout, planning.SearchOutcome)
    answer, reason, feedback = None, "", ""
    if outcome is None:
        reason = planning.killed_reason(execution) or "program_error"
        feedback = f"The program did not finish the search ({reason}):\n{execution.as_text(1500)}"
    elif outcome.status == "error":
        reason, feedback = "program_error", f"Your functions raised {outcome.error}"
    elif outcome.status == "exhausted":
        reason = "search_exhausted"
        feedback = f"The search expanded all {outcome.expanded} reachable states without a goal state."
    elif outcome.status != "found":
        reason = outcome.status
        feedback = f"The search stopped at its {outcome.status.replace('_', ' ')} after {outcome.expanded} states."
    else:
        replayed = planning.replay_texts(stepper, instance, outcome.plan or [])
        if replayed.illegal is not None:
            reason, feedback = "unsound_successors", f"The plan found is illegal at {replayed.illegal}."
        elif not stepper.is_goal(instance, replayed.state):
            reason, feedback = "wrong_goal_test", "The plan found is legal but does not reach the goal."
        else:
            reason = "goal"
            answer = stepper.assemble(instance, replayed.steps)
            step.answer = answer  # assembled by csp from the plan: the step printed no answer itself
    step.reason, step.feedback = reason, feedback
    return answer, reason, feedback


@register_method("tos")
class ThoughtOfSearch(dspy.Module):
    """One WriteSearchFunctions call (served by the task model), then csp's search on the functions."""

    ROLES: ClassVar[dict[str, Role]] = {"write": "task"}
    PLAIN_ONLY: ClassVar[str] = ("it plans through the step-wise protocol, which speaks the task's own action texts (csp.variants renames question and answer only)")
    KIND: ClassVar[str] = "tos"

    def __init__(self, task: Task, *, max_nodes: int = 200_000, search_s: float = 40.0, timeout_s: float = 50.0,
                 memory_mb: int = 4096):
        super().__init__()
        self.task = task
        self.limits = SearchSettings(max_nodes=max_nodes, search_s=search_s,
                                     config=sandbox.SandboxConfig(timeout_s=timeout_s, memory_mb=memory_mb))
        self.write = dspy.Predict(WriteSearchFunctions)

    @classmethod
    def refusal(cls, task: Task) -> str | None:
        """Why the method cannot run on `task` (None: it can)."""
        return planning.discrete_stepwise_refusal(cls.KIND, task)

    def _start(self, problem: Instance | None) -> tuple[Instance, Transcript, str]:
        """The instance to plan from, a fresh transcript and the task's action syntax for the prompt."""
        if problem is None:
            raise ValueError(f"{self.KIND} needs the instance (problem=...) to test and execute its functions")
        problem = planning.scene(problem)  # a closed loop re-plans from where things are now
        syntax = planning.action_examples(self.task, problem)  # type: ignore[arg-type]  # refused unless step-wise
        return problem, Transcript(), syntax

    def forward(self, question: str, problem: Instance | None = None, **_: object) -> MethodResult:
        problem, trace, syntax = self._start(problem)
        written = self.write(question=question, action_syntax=syntax, feedback="")
        code = extract_code(written.program) or extract_code(written.reasoning)
        answer, reason, _feedback = search_plan(self.task, problem, code, self.limits, trace, round_no=0,
                                                reasoning=written.reasoning)
        return planning.result(answer or "", trace, stop_reason=reason)
