"""The sandbox exposes csp_toolkit only to methods that ask for it, and never csp."""

import dspy
from dspy.utils.dummies import DummyLM

from csp import sandbox
from csp.methods.code_answer import CodeAnswer
from csp.methods.code_answer_toolkit import CodeAnswerWithToolkit
from csp.methods.csp_toolkit import toolkit_sandbox
from csp.tasks.base import get_task

PROBE = """
import importlib
from csp_toolkit import search
found = search.bfs(0, lambda n: [n + 1], lambda n: n == 3)
print("toolkit", found.cost)
try:
    importlib.import_module("csp")
except ImportError:
    print("csp hidden")
else:
    print("csp visible")
"""


def test_a_sandboxed_program_imports_csp_toolkit_but_not_csp():
    run = sandbox.run(PROBE, timeout_s=30, config=toolkit_sandbox())
    assert run.stdout.split("\n")[:2] == ["toolkit 3.0", "csp hidden"], run.stderr[-2000:]


def test_the_default_sandbox_does_not_expose_the_toolkit():
    run = sandbox.run("import csp_toolkit", timeout_s=30)
    assert run.exit_code != 0 and "ModuleNotFoundError" in run.stderr


# One program that needs the toolkit: Hungarian assignment of three boxes to three lifters in BoxLift's format.
PROGRAM = """```python
from csp_toolkit.assignment import hungarian
pairs, _ = hungarian([[0, 1, 1], [1, 0, 1], [1, 1, 0]])
weights = [10, 20, 30]
print('<<<Step 1: [' + ', '.join(f'({weights[r]}, [{c}])' for r, c in pairs) + ']>>>')
```"""


def run_method(cls):
    task = get_task("boxlift")
    lm = DummyLM([{"reasoning": "match boxes to lifters", "program": PROGRAM}])
    with dspy.context(lm=lm):
        return cls(task, timeout_s=30)(question="Boxes [10, 20, 30], lifters [30, 30, 30].")


def test_only_the_toolkit_method_runs_its_program_with_the_toolkit():
    assert run_method(CodeAnswerWithToolkit).program_output.strip() == "<<<Step 1: [(10, [0]), (20, [1]), (30, [2])]>>>"
    plain = run_method(CodeAnswer)
    assert not (plain.program_output or "").strip()
    assert "ModuleNotFoundError" in plain.trace[0].execution.stderr


def test_toolkit_instructions_list_the_api():
    program = CodeAnswerWithToolkit(get_task("boxlift"))
    text = program.write.signature.instructions
    assert "csp_toolkit" in text and "search.astar(" in text and "cpsat.assign(" in text
    assert "csp_toolkit" not in CodeAnswer(get_task("boxlift")).write.signature.instructions
