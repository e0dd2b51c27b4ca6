"""DSPy's CodeInterpreter protocol and the `python` tool, backed by the sandbox."""

from __future__ import annotations

import dspy
import pytest
from dspy.primitives.code_interpreter import (
    CodeExecutionError,
    CodeInterpreter,
    CodeInterpreterError,
    FinalOutput,
)

from csp.sandbox import SandboxConfig, SandboxInterpreter, python_tool

FAST = SandboxConfig(timeout_s=5)


def test_implements_the_protocol_and_keeps_state_across_cells():
    interp = SandboxInterpreter(config=FAST)
    assert isinstance(interp, CodeInterpreter)
    assert interp.execute("x = 20\nprint('first')") == "first\n"
    assert interp.execute("print(x + y)", variables={"y": 22}) == "42\n"  # earlier output is not repeated
    assert interp.execute("import numpy as np\nprint(np.int64(x) * 2)") == "40\n"
    interp.shutdown()


def test_submit_returns_final_output():
    interp = SandboxInterpreter(config=FAST)
    assert interp.execute("SUBMIT(answer=[1, 2])") == FinalOutput({"answer": [1, 2]})
    assert interp.execute("SUBMIT('plan')") == FinalOutput("plan")


def test_errors_map_to_dspy_types():
    interp = SandboxInterpreter(config=FAST)
    with pytest.raises(SyntaxError):
        interp.execute("def (")
    with pytest.raises(CodeExecutionError, match="ZeroDivisionError"):
        interp.execute("1 / 0")
    with pytest.raises(CodeExecutionError, match="timeout"):
        SandboxInterpreter(config=SandboxConfig(timeout_s=1)).execute("while True: pass")
    assert interp.execute("print('still usable')") == "still usable\n"  # failed cells are not replayed


def test_host_tools_are_refused():
    with pytest.raises(CodeInterpreterError):
        SandboxInterpreter(tools={"f": lambda: 1}).start()


@pytest.mark.filterwarnings("ignore:ProgramOfThought is deprecated")
def test_program_of_thought_runs_its_code_in_the_sandbox():
    lm = dspy.utils.DummyLM([
        {"reasoning": "add", "generated_code": "```python\nSUBMIT(answer=str(2 + 3))\n```"},
        {"reasoning": "done", "answer": "5"},
    ])
    outputs = []

    class Recording(SandboxInterpreter):
        def execute(self, code, variables=None):
            outputs.append(super().execute(code, variables))
            return outputs[-1]

    pot = dspy.ProgramOfThought("question -> answer", interpreter_factory=lambda: Recording(config=FAST))
    with dspy.context(lm=lm):
        assert pot(question="2 + 3?").answer == "5"
    assert outputs == [FinalOutput({"answer": "5"})]


def test_python_tool_returns_output_text():
    tool = python_tool(FAST)
    assert isinstance(tool, dspy.Tool) and tool.name == "python"
    assert tool(code="print(sum(range(5)))").strip() == "10"
    failed = tool(code="import sys; sys.exit('bad plan')")
    assert "bad plan" in failed and "[exit 1" in failed
