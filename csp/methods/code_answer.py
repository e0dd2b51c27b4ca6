"""Code Answer: think step by step, write one program (one WriteProgram call), run it in the sandbox.

The answer is the program's output when it parses as an answer, else the response text
(reasoning and program), as in CSP's first round; the published evaluation's "either passes"
is reported beside it by the runner.
"""

from __future__ import annotations

from typing import ClassVar

import dspy

from csp import sandbox
from csp.methods.base import answer_from, extract_code
from csp.methods.registry import register_method
from csp.methods.result import ExecutionRecord, MethodResult, ProgramWrite, Transcript
from csp.provenance import Role
from csp.signatures import WriteProgram
from csp.tasks.base import Task


@register_method("code_answer")
class CodeAnswer(dspy.Module):
    """One program, one run (its `write` predictor is served by the task model)."""

    ROLES: ClassVar[dict[str, Role]] = {"write": "task"}

    def __init__(self, task: Task, *, timeout_s: float = 50.0, memory_mb: int = 4096):
        super().__init__()
        self.task = task
        self.timeout_s = timeout_s
        self.memory_mb = memory_mb
        self.write = dspy.Predict(self.program_signature())

    def program_signature(self) -> type[dspy.Signature]:
        """The signature of the one program's call."""
        return WriteProgram

    def sandbox_config(self) -> sandbox.SandboxConfig | None:
        """Extra sandbox settings for this method's programs (none: the sandbox's defaults)."""
        return None

    def forward(self, question: str, **_: object) -> MethodResult:
        generated = self.write(question=question)
        response_text = f"{generated.reasoning or ''}\n{generated.program or ''}".strip()
        code = extract_code(generated.program) or extract_code(generated.reasoning)
        execution = None
        program_output = None
        if code is not None:
            execution = ExecutionRecord.from_execution(
                sandbox.run(code, timeout_s=self.timeout_s, memory_mb=self.memory_mb, config=self.sandbox_config()))
            program_output = execution.stdout
        answer, source = answer_from(self.task, program_output, response_text)
        step = ProgramWrite(reasoning=generated.reasoning, program=code, no_code=code is None, execution=execution,
                            answer=answer, answer_source=source)
        return MethodResult(answer=answer, response_text=response_text, trace=Transcript([step]),
                            program_output=program_output, stop_reason="answered")
