"""A closed-loop trial of one instance: the task's simulator asks the method for a plan each time the
scene changes; every planner call's prediction is kept for the transcript."""

from __future__ import annotations

from typing import Any

import dspy
from pydantic import BaseModel

from csp.context import evaluating
from csp.methods.result import MethodResult
from csp.tasks.base import ClosedLoopTask, Instance, PlanRequest, Task, TrialRecord, Verdict
from csp.variants.view import VariantTask


class ClosedLoop:
    """One trial: the method is the planner; the trial's record and verdict are the task's."""

    def __init__(self, task: ClosedLoopTask[Any], instance: Instance, program: dspy.Module, options: BaseModel,
                 view: Task | VariantTask | None = None):
        self.task = task
        self.view = view if isinstance(view, VariantTask) else None  # a variant's renaming, if any
        self.instance = instance
        self.program = program
        self.options = options  # the task's trial options (its trial_options_model)
        self.plans: list[MethodResult] = []
        self.result: TrialRecord | None = None

    def plan(self, request: PlanRequest) -> str:
        """The planner the simulator calls: the method's answer text for the scene it hands over.

        The scene as it is now is marked as the instance under evaluation (csp.context) around the call,
        so the oracle plans from where the boxes are, not from where they started.
        """
        question = self.view.prompt(self.instance, request.prompt) if self.view else request.prompt
        with evaluating(request.scene):
            pred = self.program(question=question, problem=self.instance)
        self.plans.append(pred)
        return self.view.to_plain(pred.answer) if self.view else pred.answer

    def run(self) -> MethodResult:
        """Run the trial; the result holds the last plan, every plan call's trace and the trial record."""
        self.result = self.task.run_trial(self.instance, self.plan, self.options)
        trial = self.result.model_dump(mode="json")
        return MethodResult.from_plan_calls(
            self.plans, stop_reason=trial.get("reason", ""),
            extra={"trial": {k: v for k, v in trial.items() if k not in {"log", "frames"}},
                   "trial_log": trial.get("log", []), "plan_calls": len(self.plans)})

    def verdict(self) -> Verdict:
        """The task's verdict of the finished trial."""
        if self.result is None:
            raise RuntimeError("the trial has not run")
        return self.task.trial_verdict(self.instance, self.result)
