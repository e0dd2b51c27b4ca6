"""The native families' PDDL encodings are faithful on their instances: each reference plan, written as the
domain's actions, is a valid PDDL plan of the encoded problem, and maps back to a valid answer at the same cost."""

from __future__ import annotations

import pytest

from csp.tasks.base import all_task_names, get_task
from csp.tasks.offers import PddlEncoding
from csp.tasks.pddl.encoding import encoding_of
from csp.tasks.pddl.reader import read
from csp.tasks.pddl.validator import validate
from csp.tasks.store import load_instances


@pytest.mark.parametrize("name", ["gridworld", "blocksworld"])
def test_reference_plans_are_pddl_plans_and_map_back_at_the_same_cost(name):
    task = get_task(name)
    encoding = encoding_of(task)
    assert encoding is not None
    for instance in load_instances(name)[::35]:  # one instance of every fifth tier
        domain, problem = read(encoding.domain(), encoding.problem(instance))
        steps = encoding.steps(instance, task.parse(instance.reference.answer))
        assert validate(domain, problem, steps).valid, instance.id
        verdict = task.check(instance, encoding.answer(instance, steps))
        assert verdict.valid and verdict.metrics["cost"] == instance.reference.cost == len(steps), instance.id


def test_blocksworld_and_gridworld_offer_an_encoding_that_keeps_the_protocol_of_its_slot():
    offering = {name: load for name in all_task_names() if (load := get_task(name).offers.pddl_encoding) is not None}
    assert sorted(offering) == ["blocksworld", "gridworld"]
    assert all(isinstance(load(), PddlEncoding) for load in offering.values())
