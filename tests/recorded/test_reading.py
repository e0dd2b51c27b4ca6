"""csp's reading of raw responses through a set's words: one rule each, on a small logistics-like domain."""

from __future__ import annotations

import pytest

from csp.recorded.reading import read_line, read_response, vocabulary
from csp.tasks.base import ParseError
from csp.tasks.pddl.models import GroundAction
from csp.tasks.pddl.reader import read

DOMAIN = """(define (domain carry)
  (:requirements :strips)
  (:predicates (truck ?t) (plane ?a) (at ?x ?l) (in ?p ?v))
  (:action load-truck :parameters (?p ?t ?l)
    :precondition (and (truck ?t) (at ?t ?l) (at ?p ?l)) :effect (and (in ?p ?t) (not (at ?p ?l))))
  (:action load-airplane :parameters (?p ?a ?l)
    :precondition (and (plane ?a) (at ?a ?l) (at ?p ?l)) :effect (and (in ?p ?a) (not (at ?p ?l))))
  (:action drive :parameters (?t ?from ?to)
    :precondition (and (truck ?t) (at ?t ?from)) :effect (and (at ?t ?to) (not (at ?t ?from)))))
"""
PROBLEM = """(define (problem p) (:domain carry) (:objects p0 p1 t0 a0 l0-0 l0-1)
  (:init (truck t0) (plane a0) (at t0 l0-0) (at a0 l0-0) (at p0 l0-0) (at p1 l0-1))
  (:goal (and (in p0 a0))))
"""
ACTIONS = {"load-truck": "load {} into {} at {}", "load-airplane": "load {} into {} at {}",
           "drive": "drive the {} from {} to {}"}
ENCODED = {"p": "package_{}", "t": "truck_{}", "a": "airplane_{}", "l": "location_{}_{}"}


@pytest.fixture(scope="module")
def world():
    domain, problem = read(DOMAIN, PROBLEM)
    return vocabulary(problem, ACTIONS, ENCODED), domain, problem


def _line(world, text):
    vocab, domain, problem = world
    return read_line(text, vocab, domain, problem)


def test_actions_worded_alike_are_told_apart_by_their_objects(world):
    assert _line(world, "load package_0 into truck_0 at location_0_0") == GroundAction(
        name="load-truck", args=("p0", "t0", "l0-0"))
    assert _line(world, "2. Load package_0 into airplane_0 at location_0_0.").name == "load-airplane"


def test_the_words_between_objects_are_not_read_but_the_object_count_is(world):
    assert _line(world, "**Drive truck_0 from location_0_0 over to location_0_1**") == GroundAction(
        name="drive", args=("t0", "l0-0", "l0-1"))
    wrong = _line(world, "drive truck_0 to location_0_1")
    assert isinstance(wrong, ParseError) and "names 2 objects where 'drive' takes 3" in wrong.message


def test_asides_and_explanations_are_not_part_of_the_action(world):
    expected = GroundAction(name="drive", args=("t0", "l0-0", "l0-1"))
    assert _line(world, "drive truck_0 from location_0_0 to location_0_1 (package_1 waits at location_0_1)") == expected
    assert _line(world, "drive truck_0 from location_0_0 to location_0_1: since package_1 is there") == expected


def test_prose_is_skipped_and_pddl_lines_are_read_as_pddl(world):
    assert _line(world, "First we need the truck next to the package.") is None
    assert _line(world, "(load-truck p0 t0 l0-0)") == GroundAction(name="load-truck", args=("p0", "t0", "l0-0"))


def test_short_names_drop_the_word_every_object_shares():
    from csp.recorded.reading import short_names

    assert short_names({"red block": "a", "blue block": "b"}) == {"red": "a", "blue": "b"}
    assert short_names({"package_0": "p0", "truck_0": "t0"}) == {}  # nothing shared: no short names


def test_a_plan_stated_again_counts_once(world):
    vocab, domain, problem = world
    text = ("1. load package_0 into airplane_0 at location_0_0\nSo the plan is:\n"
            "1. load package_0 into airplane_0 at location_0_0\n[PLAN END]\n1. drive truck_0 from x to y")
    plan = read_response(text, vocab, domain, problem)
    assert plan.steps == [GroundAction(name="load-airplane", args=("p0", "a0", "l0-0"))]
