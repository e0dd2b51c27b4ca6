"""Only Question: the question alone, one AnswerDirectly call, its answer field is the answer."""

from __future__ import annotations

from typing import ClassVar

import dspy

from csp.methods.registry import register_method
from csp.methods.result import DirectAnswer, MethodResult, Transcript
from csp.provenance import Role
from csp.signatures import AnswerDirectly
from csp.tasks.base import Task


@register_method("only_question")
class OnlyQuestion(dspy.Module):
    """One call, no code, no feedback (its `answer` predictor is served by the task model)."""

    ROLES: ClassVar[dict[str, Role]] = {"answer": "task"}

    def __init__(self, task: Task):
        super().__init__()
        self.task = task
        self.answer = dspy.Predict(AnswerDirectly)

    def forward(self, question: str, **_: object) -> MethodResult:
        text = str(self.answer(question=question).answer or "")
        return MethodResult(answer=text, response_text=text, trace=Transcript([DirectAnswer(answer=text)]),
                            stop_reason="answered")
