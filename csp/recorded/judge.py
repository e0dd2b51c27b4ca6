"""Judging a recorded answer by csp's strict validator, once per reading: the harness's extracted plan, the raw response."""

from __future__ import annotations

from csp.recorded.reading import read_response, vocabulary
from csp.run.external import ReadingVerdict
from csp.tasks.base import ParseError, Scoring, Verdict
from csp.tasks.pddl.answer import plan_text
from csp.tasks.pddl.family import PddlInstance, PddlTask


def _checked(task: PddlTask, instance: PddlInstance, lines: list[str]) -> Verdict:
    """The verdict a csp answer of these lines gets (the same parse and validator as any run)."""
    return task.check(instance, "<<<\n" + "\n".join(lines) + "\n>>>", Scoring.STRICT)


def judge_extracted(task: PddlTask, instance: PddlInstance, lines: list[str]) -> ReadingVerdict:
    """csp's verdict on the harness's own translation of the answer into PDDL actions."""
    verdict = _checked(task, instance, lines) if lines else Verdict.fail("malformed", "the extracted plan is empty")
    return ReadingVerdict(reading="extracted", verdict=verdict, steps=len(lines) if lines else None)


def with_second_opinion(task: PddlTask, instance: PddlInstance, judged: ReadingVerdict, lines: list[str],
                        label: bool | None) -> ReadingVerdict:
    """The verdict with unified-planning's validator's on the same actions, where csp and the label differ on
    legality (a validator fault would show as the two validators disagreeing)."""
    from csp.tasks.pddl.answer import parse_plan
    from csp.tasks.pddl.up_check import up_valid

    legality = judged.verdict.valid or judged.verdict.code in {"precondition_unsatisfied", "goal_not_reached"}
    plan = parse_plan("<<<\n" + "\n".join(lines) + "\n>>>")
    if label is None or judged.verdict.valid == label or not legality or isinstance(plan, ParseError):
        return judged
    return judged.model_copy(update={"independent_valid": up_valid(task.domain_text, instance.problem, plan.steps)})


def judge_raw(task: PddlTask, instance: PddlInstance, response: str, actions: dict[str, str],
              encoded_objects: dict[str, str]) -> ReadingVerdict:
    """csp's verdict on the whole response, read by csp.recorded.reading through the set's words."""
    domain, problem = task.model(instance)
    plan = read_response(response, vocabulary(problem, actions, encoded_objects), domain, problem)
    if isinstance(plan, ParseError):
        return ReadingVerdict(reading="raw", verdict=Verdict.fail(plan.code, plan.message))
    return ReadingVerdict(reading="raw", verdict=_checked(task, instance, plan_text(plan.steps).splitlines()),
                          steps=len(plan.steps))
