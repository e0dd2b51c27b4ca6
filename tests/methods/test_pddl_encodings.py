"""The native families' PDDL encodings are faithful on their instances: each reference plan, written as the
domain's actions, is a valid PDDL plan of the encoded problem, and maps back to a valid answer at the same cost."""

from __future__ import annotations

import itertools
import json

import pytest

from csp.tasks.base import get_task
from csp.tasks.pddl.encodings.blocksworld import ENCODING as BLOCKS
from csp.tasks.pddl.encodings.gridworld import ENCODING as GRID
from csp.tasks.pddl.encodings.gridworld import cell_object
from csp.tasks.pddl.generators.blocksworld import pddl_steps
from csp.tasks.pddl.models import GroundAction
from csp.tasks.pddl.reader import read
from csp.tasks.pddl.validator import validate
from csp.tasks.store import load_instances


def grid_actions(instance) -> list[GroundAction]:
    cells = json.loads(instance.reference.answer)
    return [GroundAction(name="move", args=(cell_object(a), cell_object(b))) for a, b in itertools.pairwise(cells)]


def blocks_actions(instance) -> list[GroundAction]:
    plan = get_task("blocksworld").parse(instance.reference.answer)
    return pddl_steps(instance, [(m.block, int(m.source), int(m.dest)) for m in plan.moves])


@pytest.mark.parametrize(("name", "encoding", "actions"), [("gridworld", GRID, grid_actions),
                                                          ("blocksworld", BLOCKS, blocks_actions)])
def test_reference_plans_are_pddl_plans_and_map_back_at_the_same_cost(name, encoding, actions):
    task = get_task(name)
    for instance in load_instances(name)[::35]:  # one instance of every fifth tier
        domain, problem = read(encoding.domain(), encoding.problem(instance))
        steps = actions(instance)
        assert validate(domain, problem, steps).valid, instance.id
        verdict = task.check(instance, encoding.answer(instance, steps))
        assert verdict.valid and verdict.metrics["cost"] == instance.reference.cost == len(steps), instance.id
