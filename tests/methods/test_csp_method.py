"""Every branch of the CSP loop, scripted with DSPy's DummyLM on a Gridworld instance."""

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.dummies import DummyLM

from csp.methods.csp import CodeAsSymbolicPlanner
from csp.methods.result import ComplexityCheck
from csp.tasks.base import get_task
from csp.tasks.store import load_instances

TASK = get_task("gridworld")
INSTANCE = load_instances("gridworld")[0]
GOOD = INSTANCE.reference.answer
BAD = '["C9,9"]'


def program_printing(text: str) -> str:
    return f"```python\nanswer = {text!r}\nfor _ in range(1):\n    print('<<<' + answer + '>>>')\n```"


def plan(text: str) -> dict:
    return {"reasoning": "search the grid", "program": program_printing(text)}


CORRECT = {"check_program": "```python\nimport sys\nsys.stdin.read()\nprint('Correct')\n```"}
WRONG = {"check_program": "```python\nprint('Incorrect: the walk leaves the grid')\n```"}


def steer(decision: str, guidance: str = "") -> dict:
    return {"decision": decision, "guidance": guidance}


def run(answers: list[dict], **kwargs):
    lm = DummyLM(answers)
    method = CodeAsSymbolicPlanner(TASK, timeout_s=kwargs.pop("timeout_s", 10), **kwargs)
    with dspy.context(lm=lm, adapter=ChatAdapter()):
        pred = method(question=TASK.prompt(INSTANCE))
    return pred, lm


def kinds(pred) -> list[str]:
    return [step.kind for step in pred.trace]


def test_return_at_round_one_gives_the_program_output():
    pred, _ = run([plan(GOOD), CORRECT, steer("return")])
    assert pred.stop_reason == "returned" and pred.rounds == 1
    assert TASK.check(INSTANCE, pred.answer).valid
    assert pred.answer == pred.program_output
    assert kinds(pred) == ["task_llm", "check_llm", "complexity", "steer_llm"]


def test_terminate_stops_with_the_current_answer():
    pred, _ = run([plan(BAD), WRONG, steer("terminate")])
    assert pred.stop_reason == "terminated" and pred.rounds == 1
    assert not TASK.check(INSTANCE, pred.answer).valid


def test_guidance_reaches_the_next_round_and_leads_to_success():
    pred, lm = run([plan(BAD), WRONG, steer("continue", "Use BFS distances and a subset DP."),
                    plan(GOOD), CORRECT, steer("return")])
    assert pred.stop_reason == "returned" and pred.rounds == 2
    assert TASK.check(INSTANCE, pred.answer).valid
    second_task_call = lm.history[3]["messages"][-1]["content"]
    assert "Use BFS distances and a subset DP." in second_task_call
    # The execution output reaches TaskLLM only through the guidance, never directly.
    assert "Incorrect: the walk leaves the grid" not in second_task_call
    task_steps = [s for s in pred.trace if s.kind == "task_llm"]
    assert task_steps[1].guidance == "Use BFS distances and a subset DP."


def test_rounds_exhausted_forces_acceptance_without_checking_the_last_round():
    pred, lm = run([plan(BAD), WRONG, steer("continue", "try again"), plan(BAD)], max_rounds=2)
    assert pred.stop_reason == "rounds_exhausted" and pred.rounds == 2
    assert kinds(pred) == ["task_llm", "check_llm", "complexity", "steer_llm", "task_llm"]
    assert len(lm.history) == 4


def test_no_code_falls_back_to_the_response_text():
    pred, _ = run([{"reasoning": "I will answer directly.", "program": f"The walk is <<<{GOOD}>>>"}, CORRECT,
                   steer("return")])
    assert pred.trace[0].no_code is True
    assert pred.program_output is None
    assert TASK.check(INSTANCE, pred.answer).valid


def test_program_that_times_out_is_reported_to_steer():
    pred, lm = run([{"reasoning": "", "program": "```python\nwhile True:\n    pass\n```"}, WRONG,
                    steer("terminate")], timeout_s=1)
    execution = pred.trace[0].execution
    assert execution.timed_out is True
    steer_prompt = lm.history[2]["messages"][-1]["content"]
    assert "time limit" in steer_prompt


def test_checker_without_code_is_asked_again_then_reported_as_failed():
    no_code = {"check_program": "It looks fine to me."}
    pred, lm = run([plan(GOOD), no_code, no_code, no_code, steer("return")], checker_attempts=3)
    checks = [s for s in pred.trace if s.kind == "check_llm"]
    assert len(checks) == 3 and all(c.failure == "no code" for c in checks)
    assert "CheckLLM failed" in lm.history[-1]["messages"][-1]["content"]


def test_crashing_checker_is_asked_again_and_its_later_verdict_used():
    crash = {"check_program": "```python\nraise SystemExit(3)\n```"}
    pred, lm = run([plan(GOOD), crash, CORRECT, steer("return")])
    checks = [s for s in pred.trace if s.kind == "check_llm"]
    assert [c.execution.exit_code for c in checks] == [3, 0]
    assert "Correct" in lm.history[-1]["messages"][-1]["content"]


def test_without_checker_no_check_call_is_made():
    pred, lm = run([plan(GOOD), steer("return")], use_checker=False)
    assert "check_llm" not in kinds(pred) and len(lm.history) == 2
    assert "no checker" in lm.history[-1]["messages"][-1]["content"]


def test_without_complexity_checker_no_score_is_given():
    pred, lm = run([plan(GOOD), CORRECT, steer("return")], use_complexity=False)
    assert "complexity" not in kinds(pred)
    assert "complexity checker disabled" in lm.history[-1]["messages"][-1]["content"]


@pytest.mark.parametrize("scorer", ["ast", "paper"])
def test_scorer_choice_reaches_the_trace(scorer):
    pred, _ = run([plan(GOOD), CORRECT, steer("return")], scorer=scorer)
    step = next(s for s in pred.trace if isinstance(s, ComplexityCheck))
    assert step.report is not None and step.report.scorer == scorer


def test_max_rounds_must_be_positive():
    with pytest.raises(ValueError):
        CodeAsSymbolicPlanner(TASK, max_rounds=0)


def test_validator_feedback_upper_bound_replaces_checkllm_with_the_validator():
    lm = DummyLM([plan(BAD), steer("continue", "fix it"), plan(GOOD), steer("return")])
    method = CodeAsSymbolicPlanner(TASK, timeout_s=10, checker="validator")
    with dspy.context(lm=lm, adapter=ChatAdapter()):
        pred = method(question=TASK.prompt(INSTANCE), problem=INSTANCE)
    assert "check_llm" not in kinds(pred) and len(lm.history) == 4
    first_verdict = TASK.check(INSTANCE, BAD)
    assert f"Incorrect: {first_verdict.code}" in lm.history[1]["messages"][-1]["content"]
    assert "Correct" in lm.history[3]["messages"][-1]["content"]
    assert TASK.check(INSTANCE, pred.answer).valid


def test_validator_feedback_needs_the_instance():
    method = CodeAsSymbolicPlanner(TASK, timeout_s=10, checker="validator")
    with dspy.context(lm=DummyLM([plan(GOOD)]), adapter=ChatAdapter()), pytest.raises(ValueError, match="needs the instance"):
        method(question=TASK.prompt(INSTANCE))
