"""Code Interpreter: a tool-using agent (dspy.ReAct) whose only tool runs Python in the project's sandbox.

The paper used a vendor's hosted code interpreter; here the agent is DSPy's ReAct over the
InterpretWithPython signature with one tool, `python` (csp.sandbox.python_tool: every call is a
fresh sandboxed program, no network, `timeout_s` per call). At most `max_iters` tool calls
(the `finish` call counts), then ReAct's extraction step writes the final answer. The answer is
that final answer text; the last tool output is kept as `program_output` so the published
"either passes" scoring can see it.
"""

from __future__ import annotations

from typing import ClassVar

import dspy

from csp.methods.registry import register_method
from csp.methods.result import FinalAnswer, MethodResult, ToolCall, Transcript
from csp.provenance import Role
from csp.sandbox import python_tool
from csp.sandbox.models import SandboxConfig
from csp.signatures import InterpretWithPython
from csp.tasks.base import Task


@register_method("code_interpreter")
class CodeInterpreter(dspy.Module):
    """ReAct with a sandboxed Python tool (`agent.react` and `agent.extract` are both served by the task model)."""

    ROLES: ClassVar[dict[str, Role]] = {"agent": "task"}

    def __init__(self, task: Task, *, max_iters: int = 6, timeout_s: float = 50.0, memory_mb: int = 4096):
        super().__init__()
        if max_iters < 1:
            raise ValueError("max_iters must be at least 1")
        self.task = task
        self.max_iters = max_iters
        tool = python_tool(SandboxConfig(timeout_s=timeout_s, memory_mb=memory_mb))
        self.agent = dspy.ReAct(InterpretWithPython, tools=[tool], max_iters=max_iters)

    def forward(self, question: str, **_: object) -> MethodResult:
        result = self.agent(question=question)
        trajectory = dict(result.trajectory)
        trace = Transcript()
        last_output: str | None = None
        for i in range(self.max_iters):
            if f"tool_name_{i}" not in trajectory:
                break
            name = trajectory[f"tool_name_{i}"]
            observation = str(trajectory.get(f"observation_{i}", ""))
            trace.append(ToolCall(round=i, thought=trajectory.get(f"thought_{i}"), tool=name,
                                  args=trajectory.get(f"tool_args_{i}"), observation=observation))
            if name == "python":
                last_output = observation
        answer = str(result.answer or "")
        trace.append(FinalAnswer(round=len(trace), answer=answer))
        response_text = f"{result.get('reasoning') or ''}\n{answer}".strip()
        return MethodResult(answer=answer, response_text=response_text, trace=trace, program_output=last_output,
                            rounds=max(1, len(trace) - 1), stop_reason="answered")
