"""Only Question: the question alone, one AnswerDirectly call, its answer field is the answer."""

from __future__ import annotations

import dspy

from csp.methods.base import StepRecord, prediction
from csp.signatures import AnswerDirectly
from csp.tasks.base import Task


class OnlyQuestion(dspy.Module):
    """One call, no code, no feedback (role: `answer`, the task model)."""

    def __init__(self, task: Task):
        super().__init__()
        self.task = task
        self.answer = dspy.Predict(AnswerDirectly)

    def forward(self, question: str, **_: object) -> dspy.Prediction:
        text = str(self.answer(question=question).answer or "")
        trace = [StepRecord(kind="answer", data={"answer": text})]
        return prediction(text, text, trace, stop_reason="answered")
