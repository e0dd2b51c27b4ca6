"""HMAS-2: a central LLM planner proposes each joint step, one local LLM agent per acting robot reviews it.

No implementation for these tasks was published; the choices made here:

* Each step the planner (ProposeStep) sees the question, the executed steps, the state and every
  legal action of the task's incremental interface, never a solver's: the simulator's legal
  actions on the discrete tasks; on the motion tasks each robot's geometry-only skill library
  (wait, moves to its goal region, to points offset from obstacle corners by radius + clearance,
  to a fixed lattice; csp.motion.skills); on Shape Formation each box onto evenly spaced
  points along its colour's outline at a fixed grid of phases (csp.tasks.shape_formation.slots).
* Syntactic check: every proposed action must be copied exactly from the legal actions and the
  step must pass `apply_step` (one action per robot, no conflicts); otherwise the planner is told
  what was wrong and asked again, at most `syntax_retries` more times. A step that never passes
  ends the episode (`stop_reason: no_legal_step`).
* Review: on multi-robot tasks every robot acting in the step gets one ReviewStep call; a reply
  starting with "I Agree" (case-insensitive) is agreement, anything else an objection. With
  objections the planner re-plans once with them as feedback (again under the syntactic check)
  and that step is executed without a second review (if no re-planned step passes the syntactic
  check, the reviewed step is executed). Single-robot tasks skip the review.
* Stop at the goal or after `max_steps[task]` executed steps (`max_steps.default` otherwise, else the
  task's own `step_limit`).
  The answer is `task.assemble` of the executed steps.
"""

from __future__ import annotations

from typing import Any, ClassVar

import dspy

from csp.episode import by_text, history_text, try_step
from csp.methods.registry import register_method
from csp.methods.result import MethodResult, StepProposal, StepReview, Transcript
from csp.methods.stepwise import episode, incremental, step_limit
from csp.provenance import Role
from csp.signatures import ProposeStep, ReviewStep
from csp.tasks.base import Action, Instance, Task

AGREE = "i agree"


@register_method("hmas2")
class HMAS2(dspy.Module):
    """Central planner plus per-robot reviewers (`planner` and `reviewer` are both served by the task model)."""

    ROLES: ClassVar[dict[str, Role]] = {"planner": "task", "reviewer": "task"}
    STEPWISE: ClassVar[bool] = True  # plans through the task's own action texts: no variant renames them

    def __init__(self, task: Task, *, max_steps: dict[str, int] | int | None = None, syntax_retries: int = 2):
        super().__init__()
        self.task = task
        self.max_steps = step_limit(task, max_steps)
        self.syntax_retries = syntax_retries
        self.planner = dspy.Predict(ProposeStep)
        self.reviewer = dspy.Predict(ReviewStep)

    def forward(self, question: str, problem: Instance | None = None, **_: object) -> MethodResult:
        if problem is None:
            raise ValueError("hmas2 needs the instance (problem=...) to execute steps")
        task, instance = self.task, problem
        trace = Transcript()

        def next_step(state: Any, steps: list[list[Action]], step_no: int) -> list[Action] | None:
            step = self._propose(question, instance, state, steps, "", trace, step_no)
            if step is not None and task.multi_robot:
                objections = self._review(question, instance, state, steps, step, trace, step_no)
                if objections:
                    feedback = "Objections to your last proposal:\n" + "\n".join(objections)
                    step = self._propose(question, instance, state, steps, feedback, trace, step_no) or step
            return step

        return episode(task, instance, self.max_steps, next_step, trace, no_step="no_legal_step")

    def _propose(self, question: str, instance: Instance, state: Any, steps: list[list[Action]], feedback: str,
                 trace: Transcript, step_no: int) -> list[Action] | None:
        """A step that passes the syntactic check, asking again with the error as feedback; None if none does."""
        legal = by_text(incremental(self.task).legal_actions(instance, state))
        listing = "\n".join(legal) or "(no legal actions)"
        described = incremental(self.task).describe_state(instance, state)
        history = history_text(steps)
        for attempt in range(1 + self.syntax_retries):
            proposed = self.planner(question=question, history=history, state=described, legal_actions=listing,
                                    feedback=feedback).step
            texts = [str(t).strip() for t in proposed] if isinstance(proposed, list) else []
            problem = self._syntax_problem(instance, state, legal, texts)
            trace.append(StepProposal(round=step_no, attempt=attempt, feedback=feedback, proposed=texts,
                                      problem=problem))
            if problem is None:
                return [legal[t] for t in texts]
            feedback = f"Your last proposal {texts} was rejected: {problem}. Copy actions exactly from the legal actions."
        return None

    def _syntax_problem(self, instance: Instance, state: Any, legal: dict[str, Action], texts: list[str]) -> str | None:
        if not texts:
            return "the step has no action"
        unknown = [t for t in texts if t not in legal]
        if unknown:
            return f"{unknown[0]!r} is not a legal action"
        _, error = try_step(incremental(self.task), instance, state, [legal[t] for t in texts])
        return f"{error.code}: {error.message}" if error else None

    def _review(self, question: str, instance: Instance, state: Any, steps: list[list[Action]], step: list[Action],
                trace: Transcript, step_no: int) -> list[str]:
        """The objections of the robots acting in the step (empty when all agree)."""
        texts = [a.text for a in step]
        described = incremental(self.task).describe_state(instance, state)
        objections = []
        for robot in dict.fromkeys(a.robot for a in step):
            reply = str(self.reviewer(question=question, robot=robot, history=history_text(steps), state=described,
                                      proposed_step=texts).reply or "")
            agrees = reply.strip().lower().startswith(AGREE)
            trace.append(StepReview(round=step_no, robot=robot, reply=reply, agrees=agrees))
            if not agrees:
                objections.append(f"{robot}: {reply.strip()}")
        return objections
