"""What every method shares: the prediction shape, code extraction and the method registry."""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import dspy
from pydantic import BaseModel, Field

from csp.tasks.base import ParseError, Task

_PY_FENCE = re.compile(r"```(?:python|py|Python)?[ \t]*\n(.*?)```", re.DOTALL)


def extract_code(text: str | None) -> str | None:
    """The longest fenced Python block in `text`, or the text itself when it parses as a program."""
    if not text:
        return None
    blocks = [b for b in _PY_FENCE.findall(text) if b.strip()]
    if blocks:
        return max(blocks, key=len)
    import ast

    try:
        tree = ast.parse(text)
    except (SyntaxError, ValueError):
        return None
    # A bare expression such as a sentence that happens to parse is not a program.
    return text if any(not isinstance(node, ast.Expr) for node in tree.body) else None


class ExecutionRecord(BaseModel):
    """The parts of a sandbox execution a trace keeps."""

    stdout: str
    stderr: str
    exit_code: int | None
    timed_out: bool
    killed_reason: str | None = None
    wall_s: float

    @classmethod
    def from_execution(cls, execution: Any) -> ExecutionRecord:
        return cls(stdout=execution.stdout, stderr=execution.stderr, exit_code=execution.exit_code,
                   timed_out=execution.timed_out, killed_reason=execution.killed_reason, wall_s=execution.wall_s)

    def as_text(self, limit: int = 4000) -> str:
        """Execution output as SteerLLM reads it (stdout, then stderr and how the run ended)."""
        parts = [self.stdout[-limit:] if self.stdout else "(no output)"]
        if self.stderr.strip():
            parts.append("stderr:\n" + self.stderr[-limit:])
        if self.timed_out:
            parts.append("The program was stopped at the time limit.")
        elif self.killed_reason:
            parts.append(f"The program was killed: {self.killed_reason}.")
        elif self.exit_code:
            parts.append(f"Exit code {self.exit_code}.")
        return "\n".join(parts)


class StepRecord(BaseModel):
    """One entry of a method's trace: which role did what, with what result."""

    kind: str
    round: int = 0
    data: dict[str, Any] = Field(default_factory=dict)


def prediction(answer: str, response_text: str, trace: list[StepRecord], *, program_output: str | None = None,
               rounds: int = 1, stop_reason: str = "answered") -> dspy.Prediction:
    """The prediction every method returns, so results, transcripts and reports need no special cases."""
    return dspy.Prediction(answer=answer, response_text=response_text, program_output=program_output,
                           trace=[step.model_dump(mode="json") for step in trace], rounds=rounds,
                           stop_reason=stop_reason)


def answer_from(task: Task, program_output: str | None, response_text: str) -> tuple[str, str]:
    """One final answer: the program's output if it parses as an answer, else the response text."""
    if program_output and not isinstance(task.parse(program_output), ParseError):
        return program_output, "program_output"
    return response_text, "response_text"


def candidate_answers(pred: dspy.Prediction) -> list[str]:
    """Every answer the published evaluation would have tried (program output and response text)."""
    seen: list[str] = []
    for text in (pred.answer, pred.get("program_output"), pred.get("response_text")):
        if text and text not in seen:
            seen.append(text)
    return seen


def short(text: str | None, limit: int = 1500) -> str:
    """A text clipped for prompts, marking what was cut."""
    if not text:
        return ""
    return text if len(text) <= limit else text[: limit // 2] + "\n...[clipped]...\n" + text[-limit // 2 :]


MethodFactory = Callable[..., dspy.Module]
