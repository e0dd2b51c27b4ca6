"""Instance pages lay out every method's steps: baseline programs and tool calls, not raw JSON only."""

from csp.report.instance_page import _step


def test_code_interpreter_tool_call_shows_code_thought_and_output():
    html = _step({"kind": "tool_call", "round": 0, "data": {"thought": "run it", "tool": "python",
                                                            "args": {"code": "print(1)"}, "observation": "1\n"}})
    assert '<pre class="program">print(1)</pre>' in html
    assert "<h5>tool output</h5>" in html and "run it" in html


def test_code_answer_program_and_execution_are_laid_out_and_escaped():
    execution = {"stdout": "ok", "stderr": "", "exit_code": 0, "timed_out": False, "killed_reason": None,
                 "wall_s": 0.1}
    html = _step({"kind": "write_program", "data": {"reasoning": "r", "program": "x = 1 < 2",
                                                    "execution": execution, "answer": "a"}})
    assert '<pre class="program">x = 1 &lt; 2</pre>' in html and '<pre class="stdout">ok</pre>' in html
    assert "&quot;answer&quot;: &quot;a&quot;" in html  # what is left is shown as JSON


def test_stepwise_proposals_keep_their_fields():
    html = _step({"kind": "hmas2_propose", "data": {"attempt": 0, "proposed": ["move(a)"], "problem": None}})
    assert "<h4>hmas2 propose</h4>" in html and "move(a)" in html
