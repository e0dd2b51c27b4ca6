"""`paper` verdicts read the texts the released evaluation reads: program output vs response, which
round's program, the too-long rule (csp.published.paper.reading), per task with a released checker."""

from __future__ import annotations

import pytest

from csp.methods.result import ExecutionRecord, MethodResult, ProgramRun, Transcript
from csp.published.paper.reading import TOO_LONG, count_tokens, released_texts
from csp.run.reading import paper_verdict
from csp.tasks import store
from csp.tasks.base import get_task, task_names

RELEASED = [name for name in task_names() if get_task(name).offers.paper_reading is not None]
# What the released scripts do, written out here rather than read from the declarations under test.
JUDGES_RESPONSE = {"blocksworld": True, "boxlift": False, "boxnet": True, "boxnet_v2": True, "gridworld": True}
TOKEN_LIMIT = {"blocksworld": 2000, "boxlift": 2000, "boxnet": 2000, "boxnet_v2": 8000, "gridworld": 8000}
WRONG = "<<<no plan here>>>"


def execution(stdout: str, stderr: str = "", timed_out: bool = False) -> ExecutionRecord:
    return ExecutionRecord(stdout=stdout, stderr=stderr, exit_code=None if timed_out else 0, timed_out=timed_out,
                           killed_reason=None, wall_s=0.1)


def csp_run(*rounds: tuple[str, ExecutionRecord | None]) -> MethodResult:
    """A CSP result from (response text, execution or None) per round, as the method records it."""
    trace = Transcript([ProgramRun(round=k, program="print(...)" if ex else None, no_code=ex is None, execution=ex,
                                   answer=ex.stdout if ex else text,
                                   answer_source="program_output" if ex else "response_text")
                        for k, (text, ex) in enumerate(rounds)])
    text, last = rounds[-1]
    return MethodResult(answer=last.stdout if last else text, response_text=text, trace=trace,
                        program_output=last.stdout if last else None, rounds=len(rounds))


def test_the_tasks_with_a_released_checker_are_the_papers_five():
    assert sorted(RELEASED) == sorted(JUDGES_RESPONSE)


@pytest.fixture(scope="module", params=RELEASED)
def case(request):
    task = get_task(request.param)
    instance = store.load_instances(request.param)[0]
    right = f"Here is the plan:\n<<<{instance.reference.answer}>>>"
    return request.param, task, instance, right


def test_program_output_right_response_wrong_is_solved(case):
    name, task, instance, right = case
    verdict = paper_verdict(task, instance, csp_run((WRONG, execution(right))))
    assert verdict.valid, (name, verdict)


def test_response_right_program_output_wrong_is_solved_only_where_the_response_is_judged(case):
    name, task, instance, right = case
    verdict = paper_verdict(task, instance, csp_run((right, execution(WRONG))))
    assert verdict.valid is JUDGES_RESPONSE[name], (name, verdict)


def test_without_any_program_the_response_is_the_program_text(case):
    name, task, instance, right = case
    assert paper_verdict(task, instance, csp_run((right, None))).valid, name
    assert not paper_verdict(task, instance, csp_run((WRONG, None))).valid, name


def test_a_last_round_without_code_reads_the_first_rounds_program(case):
    # The released evaluation runs code_1_0.py, which the loop left from round 1 when the last
    # response has no code block.
    name, task, instance, right = case
    assert paper_verdict(task, instance, csp_run((WRONG, execution(right)), (WRONG, None))).valid, name
    late_right = paper_verdict(task, instance, csp_run((WRONG, execution(WRONG)), (right, None)))
    assert late_right.valid is JUDGES_RESPONSE[name], (name, late_right)


def test_only_the_last_rounds_program_is_read_when_it_wrote_one(case):
    name, task, instance, right = case
    assert not paper_verdict(task, instance, csp_run((WRONG, execution(right)), (WRONG, execution(WRONG)))).valid


def padded(answer: str, tokens: int, stderr: str = "") -> str:
    """`answer` after filler words, so that stdout + stderr counts exactly `tokens`."""
    filler = 0
    while (have := count_tokens("x." * filler + answer + stderr)) < tokens:
        filler += max(1, (tokens - have) // 2)
    assert have == tokens, (have, tokens)  # each "x." is one token: the count moves by one
    return "x." * filler + answer


def test_the_too_long_rule_at_its_limit(case):
    name, task, instance, right = case
    limit = TOKEN_LIMIT[name]
    at_limit = padded(right, limit)
    assert paper_verdict(task, instance, csp_run((WRONG, execution(at_limit)))).valid, name
    over = padded(right, limit + 1)
    verdict = paper_verdict(task, instance, csp_run((WRONG, execution(over))))
    assert not verdict.valid and verdict.code == "too_long", (name, verdict)
    assert TOO_LONG in verdict.message and str(limit + 1) in verdict.message
    # The replaced text holds no answer, so the response alone decides where it is judged.
    with_right_response = paper_verdict(task, instance, csp_run((right, execution(over))))
    assert with_right_response.valid is JUDGES_RESPONSE[name], (name, with_right_response)


def test_the_too_long_rule_counts_stderr_too():
    task, instance = get_task("blocksworld"), store.load_instances("blocksworld")[0]
    right = f"<<<{instance.reference.answer}>>>"
    stderr = "warning\n" * 1990
    assert count_tokens(right + stderr) > 2000 >= count_tokens(right)
    verdict = paper_verdict(task, instance, csp_run((WRONG, execution(right, stderr))))
    assert verdict.code == "too_long"
    assert paper_verdict(task, instance, csp_run((WRONG, execution(right, "warning\n")))).valid


def test_the_too_long_rule_applies_to_a_response_read_as_the_program_text():
    task, instance = get_task("boxlift"), store.load_instances("boxlift")[0]
    right = f"<<<{instance.reference.answer}>>>"
    assert paper_verdict(task, instance, csp_run((padded(right, 2000), None))).valid
    assert paper_verdict(task, instance, csp_run((padded(right, 2001), None))).code == "too_long"


def test_a_timed_out_program_leaves_boxlift_an_empty_text():
    task, instance = get_task("boxlift"), store.load_instances("boxlift")[0]
    right = f"<<<{instance.reference.answer}>>>"
    assert not paper_verdict(task, instance, csp_run((right, execution(right, timed_out=True)))).valid
    assert paper_verdict(task, instance, csp_run((right, execution(right)))).valid


@pytest.mark.parametrize("name", ["boxnet", "boxnet_v2", "gridworld"])
def test_a_timed_out_program_leaves_the_response_as_the_program_text(name):
    # Not visible in the verdict (the response is judged anyway), so the texts themselves are compared.
    task, instance = get_task(name), store.load_instances(name)[0]
    right = f"<<<{instance.reference.answer}>>>"
    partial = padded(WRONG, TOKEN_LIMIT[name] + 1)  # never counted: the released code keeps the response
    texts = released_texts(task.offers.paper_reading, csp_run((right, execution(partial, timed_out=True))))
    assert [(t.source, t.text) for t in texts] == [("timeout", right), ("response_text", right)]
    assert paper_verdict(task, instance, csp_run((right, execution(partial, timed_out=True)))).valid


def test_a_special_token_in_the_output_fails_as_the_released_crash():
    task, instance = get_task("gridworld"), store.load_instances("gridworld")[0]
    right = f"<<<{instance.reference.answer}>>>"
    verdict = paper_verdict(task, instance, csp_run((right, execution(right + "<|endoftext|>"))))
    assert not verdict.valid and verdict.code == "published_crash"


def test_a_task_without_a_released_checker_accepts_either_text():
    task, instance = get_task("path_drones"), store.load_instances("path_drones")[0]
    assert task.offers.paper_reading is None
    right = instance.reference.answer
    assert paper_verdict(task, instance, csp_run((WRONG, execution(right)))).valid
    assert paper_verdict(task, instance, csp_run((right, execution(WRONG)))).valid
    assert not paper_verdict(task, instance, csp_run((WRONG, execution(WRONG)))).valid
