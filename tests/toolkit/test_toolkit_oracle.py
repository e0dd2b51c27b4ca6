"""The oracle serves both toolkit methods: its programs import csp_toolkit in the sandbox and the plan passes."""

import pytest

from csp.methods.result import ProgramStep
from csp.run.evaluate import Evaluator
from csp.testing.settings import settings_for


def evaluator(*overrides):
    return Evaluator(settings_for(*overrides))


@pytest.mark.parametrize("method", ["csp_toolkit", "code_answer_toolkit"])
def test_oracle_runs_the_toolkit_methods(method):
    ev = evaluator("+task=gridworld", f"method={method}", "n=1")
    outcome = ev.evaluate(ev.instances[0])
    record, transcript = outcome.record, outcome.transcript
    assert record.success_strict and record.ratio == 1.0, record.strict
    first = transcript.trace[0]
    assert isinstance(first, ProgramStep) and first.program is not None and first.execution is not None
    assert first.program.startswith("import csp_toolkit") and first.execution.exit_code == 0
    assert "csp_toolkit" in transcript.calls[0].messages[0]["content"]  # the API reached TaskLLM's prompt
