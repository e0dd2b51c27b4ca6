"""PDDL references and cross-checks: Fast Downward's plans, unified-planning's validator agreeing with
the own one on references and mutated plans, import-pddl, Blocksworld in PDDL, the mystery variant."""

from __future__ import annotations

import random

import pytest

from csp.cli import tasks as cli
from csp.tasks.base import get_task
from csp.tasks.pddl.crosscheck import crosscheck, crosscheck_native_blocksworld
from csp.tasks.pddl.encoding import encoding_of
from csp.tasks.pddl.models import GroundAction
from csp.tasks.pddl.mutations import KINDS, mutate
from csp.tasks.pddl.references import solve
from csp.tasks.pddl.up_check import up_valid
from csp.tasks.pddl.validator import validate
from csp.tasks.store import find_instance, load_instances, tasks_root

SHIPPED = ("pddl_gripper", "pddl_ferry", "pddl_miconic", "pddl_hanoi", "pddl_logistics", "pddl_blocksworld")
GRIPPER = tasks_root() / "pddl_gripper" / "domain.pddl"
PROBLEM = """(define (problem two) (:domain gripper)
  (:objects r1 r2 - room b1 b2 - ball left right - gripper)
  (:init (at-robby r1) (free left) (free right) (at b1 r1) (at b2 r1))
  (:goal (and (at b1 r2) (at b2 r2))))
"""


@pytest.mark.parametrize("family", SHIPPED)
def test_validators_agree_on_references_and_every_kind_of_mutation(family):
    report = crosscheck(get_task(family), limit=2, seed=1)
    assert report.disagreements == []
    assert report.readings == report.readings_agree == 2  # the fast problem reading equals unified-planning's
    assert report.references == report.references_agree == 2
    assert report.mutated == 2 * len(KINDS) and report.mutated_invalid >= len(KINDS)


def test_a_mutation_that_stays_valid_is_valid_for_both():
    task = get_task("pddl_gripper")
    domain_text = GRIPPER.read_text()
    domain, problem = task.model(task.load_instance({"task": "pddl_gripper", "id": "x", "tier": 1, "seed": 0,
                                                      "problem": PROBLEM, "objects": 6}))
    plan = [GroundAction(name="pick", args=("b1", "r1", "left")), GroundAction(name="pick", args=("b2", "r1", "right")),
            GroundAction(name="move", args=("r1", "r2")), GroundAction(name="drop", args=("b1", "r2", "left")),
            GroundAction(name="drop", args=("b2", "r2", "right"))]
    swapped = [plan[1], plan[0], *plan[2:]]  # picking in the other order is still a plan
    assert validate(domain, problem, swapped).valid and up_valid(domain_text, PROBLEM, swapped)
    dropped = mutate(domain, problem, plan, "dropped", random.Random(0))
    assert not validate(domain, problem, dropped).valid and not up_valid(domain_text, PROBLEM, dropped)


def test_lm_cut_proves_small_problems_optimal():
    reference, steps = solve(GRIPPER.read_text(), PROBLEM, budget_s=2)
    assert reference.proven and reference.cost == reference.lower_bound == 5 == len(steps)


def test_without_a_proof_lama_plan_is_stored_with_an_admissible_bound():
    native = find_instance("blocksworld", "t13_00")  # optimum 24 (native proof); LM-cut needs far more than 1 s
    domain_text = (tasks_root() / "pddl_blocksworld" / "domain.pddl").read_text()
    encoding = encoding_of(get_task("blocksworld"))
    assert encoding is not None
    reference, steps = solve(domain_text, encoding.problem(native), budget_s=1)
    assert not reference.proven and "lama" in reference.solver
    assert 1 <= reference.lower_bound <= native.reference.cost <= reference.cost == len(steps)


def test_blocksworld_in_pddl_has_the_native_optimal_costs():
    native = {i.id: i for i in load_instances("blocksworld")}
    pddl = load_instances("pddl_blocksworld")
    assert len(pddl) == len(native) == 140
    for inst in pddl:
        assert inst.reference.cost == native[inst.id].reference.cost, inst.id


def test_blocksworld_native_and_both_pddl_validators_agree_on_mutated_answers():
    report = crosscheck_native_blocksworld(mutations=12, limit=3)
    assert report.disagreements == []
    assert report.references_agree == 3 and report.mutated == 36 and 0 < report.mutated_invalid < 36


def test_mystery_variant_renames_predicates_actions_and_objects():
    from csp.variants.view import view_of

    task = get_task("pddl_gripper")
    inst = load_instances("pddl_gripper")[0]
    view = view_of(task, inst, "mystery")
    question = view.prompt(inst)
    for word in ("at-robby", "pick", "drop", "gripper", "ball1", "room1"):
        assert word not in question
    answer = view.to_variant(inst.reference.answer)
    assert view.check(inst, f"<<<{answer}>>>").valid
    assert view.check(inst, f"<<<{inst.reference.answer}>>>").code == "plain_vocabulary"


def test_import_pddl_builds_a_runnable_family(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("CSP_TASKS_DIR", str(tmp_path / "tasks"))
    monkeypatch.setenv("CSP_CONF_DIR", str(tmp_path / "conf"))
    probs = tmp_path / "problems"
    probs.mkdir()
    (probs / "a.pddl").write_text(PROBLEM)
    (probs / "b.pddl").write_text(PROBLEM.replace("b2 - ball", "b2 b3 - ball").replace("(at b2 r1))", "(at b2 r1) (at b3 r2))"))
    assert cli.main(["import-pddl", str(GRIPPER), str(probs), "--name", "mine"]) == 0
    out = capsys.readouterr().out.strip()
    assert out.startswith("mine: imported 2 problems in 2 tiers by object count, 2 proven optimal") and "\n" not in out
    task = get_task("mine")
    instances = load_instances("mine")
    assert [(i.id, i.objects) for i in instances] == [("t1_00", 6), ("t2_00", 7)]
    assert all(task.check(i, i.reference.answer).valid for i in instances)
    assert (tmp_path / "conf" / "task" / "mine.yaml").read_text().count("name: mine") == 1


@pytest.mark.parametrize("edit, expected", [
    (lambda p: p.replace("(:init", "(:inot"), r"bad\.pddl: line 3: Expected"),
    (lambda p: p.replace("(:goal (and", "(:goal (and (forall (?b - ball) (at ?b r2))"), r"bad\.pddl: needs :universal"),
])
def test_import_pddl_refuses_bad_problems_in_one_line(tmp_path, monkeypatch, capsys, edit, expected):
    monkeypatch.setenv("CSP_TASKS_DIR", str(tmp_path / "tasks"))
    monkeypatch.setenv("CSP_CONF_DIR", str(tmp_path / "conf"))
    bad = tmp_path / "bad.pddl"
    bad.write_text(edit(PROBLEM))
    assert cli.main(["import-pddl", str(GRIPPER), str(bad), "--name", "mine"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err
    import re
    assert re.search(expected, err), err


def test_a_solve_keeps_fast_downwards_translation_out_of_the_working_directory(tmp_path, monkeypatch):
    # Fast Downward's driver writes `output.sas` in its working directory by default, where another solve in
    # the same directory reads it; a folder of that name there makes such a translation fail.
    (tmp_path / "output.sas").mkdir()
    monkeypatch.chdir(tmp_path)
    instance = load_instances("pddl_gripper")[0]
    reference, _steps = solve(get_task("pddl_gripper").domain_text, instance.problem)
    assert reference.proven and get_task("pddl_gripper").check(instance, reference.answer).valid
    assert [p.name for p in tmp_path.iterdir()] == ["output.sas"]


@pytest.mark.slow
def test_families_solved_at_once_in_one_directory_each_get_their_own_plans():
    from concurrent.futures import ThreadPoolExecutor

    def solve_all(family):
        task = get_task(family)
        return [task.check(i, solve(task.domain_text, i.problem)[0].answer).valid for i in load_instances(family)[:12]]

    with ThreadPoolExecutor(3) as pool:
        verdicts = dict(zip(("pddl_gripper", "pddl_miconic", "pddl_ferry"),
                            pool.map(solve_all, ("pddl_gripper", "pddl_miconic", "pddl_ferry")), strict=True))
    assert verdicts == {family: [True] * 12 for family in verdicts}
