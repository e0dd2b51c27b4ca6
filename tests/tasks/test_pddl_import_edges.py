"""import-pddl on valid PDDL that unified-planning's grammar reads narrowly, and on bad input: one line, exit 2."""

from __future__ import annotations

import re

import pytest

from csp.cli import tasks as cli
from csp.tasks.pddl import references
from csp.tasks.pddl.reader import read, read_up
from csp.tasks.pddl.references import FdRun, OutOfBudget, Unsolvable, solve
from csp.tasks.store import load_instances

GRIPPER = """; Gripper: a robot with two grippers carries balls between rooms.
(define (domain gripper)
  (:requirements :strips :typing)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper) (carry ?b - ball ?g - gripper))
  (:action move
    :parameters (?from - room ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick
    :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (at ?b ?r) (at-robby ?r) (free ?g))
    :effect (and (carry ?b ?g) (not (at ?b ?r)) (not (free ?g))))
  (:action drop
    :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (carry ?b ?g) (at-robby ?r))
    :effect (and (at ?b ?r) (free ?g) (not (carry ?b ?g)))))
"""
PROBLEM = """(define (problem one) (:domain gripper)
  (:objects r1 r2 - room b1 - ball left right - gripper)
  (:init (at-robby r1) (free left) (free right) (at b1 r1))
  (:goal (and (at b1 r2))))
"""


@pytest.fixture
def family_dirs(tmp_path, monkeypatch):
    monkeypatch.setenv("CSP_TASKS_DIR", str(tmp_path / "tasks"))
    monkeypatch.setenv("CSP_CONF_DIR", str(tmp_path / "conf"))
    return tmp_path


def _import(tmp_path, domain: str, problem: str, *extra: str) -> int:
    (tmp_path / "domain.pddl").write_text(domain)
    (tmp_path / "p.pddl").write_text(problem)
    return cli.main(["import-pddl", str(tmp_path / "domain.pddl"), str(tmp_path / "p.pddl"), "--name", "mine", *extra])


def _one_line(capsys) -> str:
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "Traceback" not in err, err
    return err


@pytest.mark.parametrize("budget", ["-1", "0"])
def test_a_budget_that_is_not_positive_is_refused(family_dirs, capsys, budget):
    assert _import(family_dirs, GRIPPER, PROBLEM, "--budget", budget) == 2
    assert "--budget must be a positive number of seconds" in _one_line(capsys)
    assert not (family_dirs / "tasks" / "mine").exists()


@pytest.mark.parametrize("requirement, edit", [
    (":derived-predicates", lambda d: d.replace(":typing)", ":typing :derived-predicates)").replace(
        "  (:action move", "  (:derived (free ?g - gripper) (not (carry ?b ?g)))\n  (:action move")),
    (":probabilistic-effects", lambda d: d.replace(":typing)", ":typing :probabilistic-effects)").replace(
        ":effect (and (at-robby ?to) (not (at-robby ?from)))",
        ":effect (probabilistic 0.9 (and (at-robby ?to) (not (at-robby ?from))))")),
])
def test_a_requirement_without_grammar_is_named_not_called_a_syntax_error(family_dirs, capsys, requirement, edit):
    assert _import(family_dirs, edit(GRIPPER), PROBLEM) == 2
    err = _one_line(capsys)
    assert re.search(rf"domain\.pddl: line 3: needs {requirement}; supported is STRIPS", err), err


def test_goal_before_init_is_read_like_init_before_goal(family_dirs, capsys):
    goal_first = PROBLEM.replace("  (:init (at-robby r1) (free left) (free right) (at b1 r1))\n", "") + ""
    goal_first = goal_first.replace("  (:goal (and (at b1 r2))))",
                                    "  (:goal (and (at b1 r2)))\n  (:init (at-robby r1) (free left) (free right) (at b1 r1)))")
    assert goal_first.index(":goal") < goal_first.index(":init")
    assert read_up(GRIPPER, goal_first) == read_up(GRIPPER, PROBLEM)
    assert read_up(GRIPPER, goal_first)[1] == read(GRIPPER, goal_first)[1]
    assert _import(family_dirs, GRIPPER, goal_first) == 0
    [instance] = load_instances("mine")
    assert instance.reference.cost == 3 and instance.problem == goal_first  # the user's text is kept as written


def test_an_object_named_like_a_predicate_is_an_object(family_dirs, capsys):
    domain = GRIPPER.replace("(free ?g - gripper) (carry", "(free ?g - gripper) (home ?r - room) (carry")
    problem = PROBLEM.replace("r1 r2 - room", "home r2 - room").replace("r1", "home").replace(
        "(at-robby home)", "(at-robby home) (home home)")
    assert read_up(domain, problem)[1] == read(domain, problem)[1]
    assert read(domain, problem)[1].objects["home"] == "room"
    assert _import(family_dirs, domain, problem) == 0
    [instance] = load_instances("mine")
    assert "(pick b1 home" in instance.reference.answer  # the plan names the user's object


@pytest.mark.parametrize("line", [5, 8, 9, 12, 17])
def test_an_unclosed_parenthesis_is_reported_at_its_own_line(family_dirs, capsys, line):
    lines = GRIPPER.splitlines()
    lines[line - 1] = lines[line - 1].rstrip()[:-1]  # one ')' lost at the end of that line
    assert _import(family_dirs, "\n".join(lines) + "\n", PROBLEM) == 2
    assert re.search(rf"domain\.pddl: line {line}: '\(' is never closed", _one_line(capsys))


def test_a_stray_closing_parenthesis_is_reported_at_its_line(family_dirs, capsys):
    assert _import(family_dirs, GRIPPER, PROBLEM.replace("(at b1 r1))", "(at b1 r1)))")) == 2
    assert "p.pddl: line 3: ')' closes the outermost form, yet line 4 continues it" in _one_line(capsys)


def test_a_provably_unsolvable_problem_is_said_to_be_unsolvable(family_dirs, capsys):
    both = PROBLEM.replace("(at b1 r2)", "(carry b1 left) (carry b1 right)")
    with pytest.raises(Unsolvable, match="proved the problem unsolvable"):
        solve(GRIPPER, both, budget_s=1)
    assert _import(family_dirs, GRIPPER, both) == 2
    assert "proved the problem unsolvable" in _one_line(capsys)


def test_a_search_out_of_time_is_not_called_unsolvable(monkeypatch):
    monkeypatch.setattr(references, "_run", lambda *a, **k: FdRun(steps=None, finished=False, bound=3, seconds=1.0))
    with pytest.raises(OutOfBudget, match=r"no plan within its budget \(A\* with LM-cut 1 s, LAMA 30 s\).*larger --budget"):
        solve(GRIPPER, PROBLEM, budget_s=1)


def test_imported_problems_keep_their_file_names_and_answer_to_them(family_dirs):
    from csp.run.selection import select
    from csp.tasks.store import find_instance, instances_hash

    (family_dirs / "domain.pddl").write_text(GRIPPER)
    folder = family_dirs / "problems"
    folder.mkdir()
    (folder / "instance-17.pddl").write_text(PROBLEM)
    (folder / "instance-3.pddl").write_text(PROBLEM.replace("b1 - ball", "b1 b2 - ball").replace("(at b1 r1))", "(at b1 r1) (at b2 r2))"))
    assert cli.main(["import-pddl", str(family_dirs / "domain.pddl"), str(folder), "--name", "mine"]) == 0
    instances = load_instances("mine")
    assert sorted(i.source for i in instances) == ["instance-17.pddl", "instance-3.pddl"]
    by_name = find_instance("mine", "instance-17")
    assert by_name.source == "instance-17.pddl" and find_instance("mine", "instance-17.pddl") == by_name
    assert [i.id for i in select(instances, n=None, tiers=None, ids=["instance-3"])] == [
        next(i.id for i in instances if i.source == "instance-3.pddl")]
    unnamed = [i.model_copy(update={"source": None}) for i in instances]
    assert "source" not in unnamed[0].model_dump()  # instances made before names were kept hash as they did
    assert instances_hash(unnamed) != instances_hash(instances)
