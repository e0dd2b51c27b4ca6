"""The ranking hints step-wise families give through the Task contract (the step-wise oracle ranks by them)."""

from __future__ import annotations

import pytest

from csp.tasks import store
from csp.tasks.base import FollowReference, ReferenceOrder, StepwiseTask, all_task_names, get_task
from csp.tasks.motion_task import TimedPaths

STEPWISE = [name for name in all_task_names() if isinstance(get_task(name), StepwiseTask)]
# The families whose step-wise library cannot hold the reference's actions; every other keeps the default.
OWN_HINTS = {"path_drones": TimedPaths, "path_racecars": TimedPaths, "shape_formation": ReferenceOrder}


@pytest.mark.parametrize("name", STEPWISE)
def test_every_stepwise_family_hints_how_its_candidates_are_ranked(name) -> None:
    instance = store.load_instances(name)[0]
    assert type(get_task(name).ranking_hint(instance)) is OWN_HINTS.get(name, FollowReference)


def test_a_motion_hint_carries_the_instance_it_was_asked_about() -> None:
    instance = store.load_instances("path_drones")[0]
    hint = get_task("path_drones").ranking_hint(instance)
    assert isinstance(hint, TimedPaths) and hint.scene is instance


def test_shape_formation_puts_the_references_own_moves_in_its_order_on_its_places() -> None:
    task = get_task("shape_formation")
    instance = store.load_instances("shape_formation")[0]
    assert instance.reference is not None
    hint = task.ranking_hint(instance)
    assert isinstance(hint, ReferenceOrder)
    steps = task.plan_steps(instance, task.parse(instance.reference.answer))
    assert [hint.position(step[0]) for step in steps] == [(k, 0.0) for k in range(len(steps))]


def test_shape_formation_without_a_reference_hints_the_default() -> None:
    task = get_task("shape_formation")
    instance = store.load_instances("shape_formation")[0].model_copy(update={"reference": None})
    assert isinstance(task.ranking_hint(instance), FollowReference)
