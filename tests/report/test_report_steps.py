"""Instance pages lay out every method's steps: baseline programs and tool calls, not raw JSON only;
steps stored by earlier runs (`kind`, `round`, `data`) load into their typed records unchanged."""

from csp.methods.result import CheckRun, ComplexityCheck, ProgramRun, StepProposal, ToolCall, Transcript
from csp.report.steps import rounds_html, step_html

EXECUTION = {"stdout": "ok", "stderr": "", "exit_code": 0, "timed_out": False, "killed_reason": None, "wall_s": 0.1}

# Lines as a run wrote them into transcripts/<id>.json before the trace was typed (a CSP round, verbatim).
STORED_CSP_ROUND = [
    {"kind": "task_llm", "round": 0, "data": {"guidance": "", "reasoning": "search it", "program": "print(1)",
                                              "no_code": False, "execution": EXECUTION, "answer": "ok",
                                              "answer_source": "program_output"}},
    {"kind": "check_llm", "round": 0, "data": {"attempt": 0, "program": None, "failure": "no code"}},
    {"kind": "complexity", "round": 0, "data": {}},
    {"kind": "steer_llm", "round": 0, "data": {"decision": "return", "guidance": "", "plan_call": 1}},
]


def step(stored: dict) -> str:
    return step_html(Transcript.model_validate([stored])[0])


def test_stored_steps_load_typed_and_are_stored_again_as_they_were():
    trace = Transcript.model_validate(STORED_CSP_ROUND)
    program, check, complexity, steer = trace
    assert isinstance(program, ProgramRun) and program.execution is not None and program.execution.stdout == "ok"
    assert isinstance(check, CheckRun) and check.failure == "no code" and check.execution is None
    assert isinstance(complexity, ComplexityCheck) and complexity.report is None
    assert steer.plan_call == 1 and steer.decision == "return"
    dumped = trace.dump()
    assert dumped[0] == STORED_CSP_ROUND[0] and dumped[2] == STORED_CSP_ROUND[2] and dumped[3] == STORED_CSP_ROUND[3]
    assert dumped[1]["data"] == {**STORED_CSP_ROUND[1]["data"], "execution": None}
    assert trace.sandbox_seconds() == 0.1 and trace.answer_rounds() == [program]


def test_csp_round_is_laid_out_by_role():
    html = rounds_html(Transcript.model_validate(STORED_CSP_ROUND))
    assert "<h4>TaskLLM: program</h4>" in html and "Answer taken from: program_output" in html
    assert "<h4>CheckLLM: attempt 1</h4><p>Failed: no code</p>" in html
    assert "score - (threshold -; scorer -)" in html and "decision <span class=\"decision\">return</span>" in html


def test_code_interpreter_tool_call_shows_code_thought_and_output():
    html = step({"kind": "tool_call", "round": 0, "data": {"thought": "run it", "tool": "python",
                                                           "args": {"code": "print(1)"}, "observation": "1\n"}})
    assert '<pre class="program">print(1)</pre>' in html
    assert "<h5>tool output</h5>" in html and "run it" in html
    assert isinstance(Transcript.model_validate([{"kind": "tool_call", "data": {}}])[0], ToolCall)


def test_code_answer_program_and_execution_are_laid_out_and_escaped():
    html = step({"kind": "write_program", "data": {"reasoning": "r", "program": "x = 1 < 2",
                                                   "execution": EXECUTION, "answer": "a"}})
    assert '<pre class="program">x = 1 &lt; 2</pre>' in html and '<pre class="stdout">ok</pre>' in html
    assert "&quot;answer&quot;: &quot;a&quot;" in html  # what is left is shown as JSON


def test_stepwise_proposals_keep_their_fields():
    stored = {"kind": "hmas2_propose", "data": {"attempt": 0, "proposed": ["move(a)"], "problem": None}}
    assert isinstance(Transcript.model_validate([stored])[0], StepProposal)
    html = step(stored)
    assert "<h4>hmas2 propose</h4>" in html and "move(a)" in html
