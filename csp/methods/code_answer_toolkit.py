"""Code Answer with the planning toolkit: one program, told csp_toolkit's API, run with the toolkit
mounted; measures the toolkit's effect without CSP's loop."""

from __future__ import annotations

import dspy

from csp import sandbox
from csp.methods.code_answer import CodeAnswer
from csp.methods.csp_toolkit import toolkit_sandbox
from csp.methods.registry import register_method
from csp.signatures import WriteProgram, with_toolkit


@register_method("code_answer_toolkit")
class CodeAnswerWithToolkit(CodeAnswer):
    """One program that may import csp_toolkit, one run (its `write` predictor is served by the task model)."""

    def program_signature(self) -> type[dspy.Signature]:
        return with_toolkit(WriteProgram)

    def sandbox_config(self) -> sandbox.SandboxConfig:
        return toolkit_sandbox()
