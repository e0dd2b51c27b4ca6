"""The PDDL family: reading, the answer format, every validator rule, the step-wise interface, the prompt."""

from __future__ import annotations

import pytest

from csp.tasks.base import IllegalAction, ParseError, all_task_names, get_task, task_names
from csp.tasks.pddl.answer import parse_plan
from csp.tasks.pddl.family import PddlInstance, PddlTask
from csp.tasks.pddl.grounding import applicable, apply, bind, first_unmet
from csp.tasks.pddl.models import GroundAction
from csp.tasks.pddl.reader import PddlError, UnsupportedPddl, read
from csp.tasks.pddl.validator import validate
from csp.tasks.store import tasks_root

GRIPPER = (tasks_root() / "pddl_gripper" / "domain.pddl").read_text()
PROBLEM = """(define (problem two) (:domain gripper)
  (:objects r1 r2 - room b1 b2 - ball left right - gripper)
  (:init (at-robby r1) (free left) (free right) (at b1 r1) (at b2 r1))
  (:goal (and (at b1 r2) (at b2 r2))))
"""
PLAN = "(pick b1 r1 left)\n(pick b2 r1 right)\n(move r1 r2)\n(drop b1 r2 left)\n(drop b2 r2 right)"


def _verdict(answer: str, problem: str = PROBLEM):
    domain, prob = read(GRIPPER, problem)
    plan = parse_plan(answer)
    assert not isinstance(plan, ParseError), plan
    return validate(domain, prob, plan.steps)


def test_reference_plan_is_valid_with_its_cost():
    verdict = _verdict(f"<<<{PLAN}>>>")
    assert verdict.valid and verdict.metrics["cost"] == 5


@pytest.mark.parametrize("answer, code, step", [
    ("(grab b1 r1 left)", "unknown_action", 0),
    ("(pick b1 r1)", "wrong_arity", 0),
    ("(pick b9 r1 left)", "unknown_object", 0),
    ("(pick b1 r1 r2)", "wrong_type", 0),
    ("(pick b1 r1 left)\n(drop b1 r2 left)", "precondition_unsatisfied", 1),  # the robot is not in r2
    ("(move r1 r1)", "precondition_unsatisfied", 0),  # equality: from and to must differ
    ("(pick b1 r1 left)\n(move r1 r2)\n(drop b1 r2 left)", "goal_not_reached", 2),
])
def test_each_rule_fails_its_own_answer(answer, code, step):
    verdict = _verdict(answer)
    assert (verdict.valid, verdict.code, verdict.step) == (False, code, step)


def test_precondition_failure_names_the_literal_and_the_step():
    verdict = _verdict("(pick b1 r1 left)\n(pick b2 r1 left)")
    assert verdict.code == "precondition_unsatisfied"
    assert "step 2 (pick b2 r1 left)" in verdict.message and "(free left)" in verdict.message


def test_negative_precondition_is_checked():
    domain_text = (tasks_root() / "pddl_miconic" / "domain.pddl").read_text()
    problem = """(define (problem m) (:domain miconic) (:objects p1 - passenger f1 f2 - floor)
      (:init (above f1 f2) (lift-at f1) (origin p1 f1) (destin p1 f2)) (:goal (served p1)))"""
    domain, prob = read(domain_text, problem)
    ok = [GroundAction(name="board", args=("f1", "p1")), GroundAction(name="up", args=("f1", "f2")),
          GroundAction(name="depart", args=("f2", "p1"))]
    assert validate(domain, prob, ok).valid
    twice = [ok[0], ok[0]]  # boarding again needs (not (boarded p1))
    verdict = validate(domain, prob, twice)
    assert verdict.code == "precondition_unsatisfied" and "(not (boarded p1))" in verdict.message


def test_answers_are_read_in_any_case_and_spacing_but_not_loosely():
    assert _verdict(f"Plan:\n<<<\n1. ( PICK  B1 r1 LEFT )\n- (pick b2 r1 right);\n{PLAN.split(chr(10), 2)[2]}\n>>>").valid
    assert isinstance(parse_plan("<<<(pick b1 (r1) left)>>>"), ParseError)
    assert isinstance(parse_plan("<<<(pick b1 r1 left) (move r1 r2)>>>"), ParseError)
    assert isinstance(parse_plan("<<<no actions here>>>"), ParseError)


def test_unsupported_requirement_is_named():
    conditional = GRIPPER.replace(":effect (and (at-robby ?to) (not (at-robby ?from)))",
                                  ":effect (and (at-robby ?to) (when (at-robby ?from) (not (at-robby ?from))))")
    with pytest.raises(UnsupportedPddl, match="conditional-effects"):
        read(conditional, PROBLEM)
    numeric = GRIPPER.replace("  (:action move", "  (:functions (fuel))\n  (:action move", 1).replace(
        "(and (at-robby ?to) (not (at-robby ?from)))", "(and (at-robby ?to) (not (at-robby ?from)) (decrease (fuel) 1))")
    with pytest.raises(UnsupportedPddl, match="numeric-fluents"):
        read(numeric, PROBLEM)


def test_malformed_problem_names_line_and_expectation():
    broken = PROBLEM.replace("(:init", "(:inot")
    with pytest.raises(PddlError, match=r"problem\.pddl: line 3: Expected"):
        read(GRIPPER, broken)


def test_shipped_families_are_registered_and_listed():
    names = all_task_names()
    assert not any(n.startswith("pddl_") for n in task_names())  # built-ins stay the paper's
    for family in ("pddl_gripper", "pddl_ferry", "pddl_miconic", "pddl_hanoi", "pddl_logistics", "pddl_blocksworld"):
        assert family in names
        assert isinstance(get_task(family), PddlTask)


def _instance() -> PddlInstance:
    return PddlInstance(task="pddl_gripper", id="t1_00", tier=1, seed=0, problem=PROBLEM, objects=6)


def test_legal_actions_are_exactly_the_applicable_groundings():
    task = get_task("pddl_gripper")
    inst = _instance()
    domain, prob = task.model(inst)
    state = task.initial_state(inst)
    legal = {a.text for a in task.legal_actions(inst, state)}
    # Brute force: every grounding of every schema the validator's rules accept in this state.
    from itertools import product
    brute = set()
    for schema in domain.schemas:
        for args in product(sorted(prob.objects), repeat=len(schema.parameters)):
            action = GroundAction(name=schema.name, args=args)
            try:
                s, binding = bind(domain, prob, action)
            except Exception:
                continue
            if first_unmet(s, binding, state) is None:
                brute.add(action.text())
    assert legal == brute and "(pick b1 r1 left)" in legal and "(move r1 r1)" not in legal
    assert {a.text() for a in applicable(domain, prob, state)} == legal


def test_stepwise_replay_reaches_the_goal_and_refuses_illegal_steps():
    task = get_task("pddl_gripper")
    inst = _instance()
    plan = task.parse(f"<<<{PLAN}>>>")
    state = task.initial_state(inst)
    for step in task.plan_steps(inst, plan):
        assert not task.is_goal(inst, state)
        state = task.apply_step(inst, state, step)
    assert task.is_goal(inst, state) and task.distance_to_goal(inst, state) == 0
    with pytest.raises(IllegalAction) as err:
        task.apply_step(inst, task.initial_state(inst), task.plan_steps(inst, task.parse("(move r2 r1)"))[0])
    assert err.value.code == "precondition_unsatisfied"
    assert task.check(inst, task.assemble(inst, task.plan_steps(inst, plan))).valid


def test_prompt_describes_domain_in_words_and_appends_pddl_on_request():
    inst = _instance()
    plain = get_task("pddl_gripper").prompt(inst)
    assert "Possible only when: at(b, r) is true" in plain and "free(g) becomes false" in plain
    assert "- at(b1, r1)" in plain and "- at(b2, r2) is true" in plain and "<<<" in plain
    assert "(:action" not in plain
    raw = get_task("pddl_gripper").configure(pddl_in_prompt=True).prompt(inst)
    assert raw.startswith(plain) and "(:action pick" in raw and "(:init (at-robby r1)" in raw


def test_apply_deletes_before_adds():
    domain, prob = read(GRIPPER, PROBLEM)
    state = apply(domain, prob, frozenset(prob.init), GroundAction(name="pick", args=("b1", "r1", "left")))
    assert ("carry", "b1", "left") in state and ("free", "left") not in state and ("at", "b1", "r1") not in state


def test_a_predicate_may_share_its_name_with_an_action():
    # PDDL keeps them apart (PDDLGym's domains name predicates after their actions).
    domain_text = GRIPPER.replace("(free ?g - gripper)", "(free ?g - gripper) (pick ?g - gripper)")
    domain, prob = read(domain_text, PROBLEM)
    assert {p.name for p in domain.predicates} >= {"pick"} and domain.schema_named("pick") is not None
    assert validate(domain, prob, [GroundAction(name="pick", args=("b1", "r1", "left"))]).code == "goal_not_reached"
