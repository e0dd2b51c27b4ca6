"""The contract every registered task keeps, checked over `all_task_names()` (built-in and PDDL families alike,
so a new family is covered the moment it registers): generation is deterministic, every stored reference is
valid, the family's canonical mutations are rejected with their rule codes and locations, no prompt holds its
reference, drawing works, a step-wise replay of the reference reaches the goal, and what a family declares it
offers (`Task.offers`, the contract's Protocols) is what it has."""

from __future__ import annotations

import json
import re
from functools import cache

import pytest
from PIL import Image

from csp.report.render import render
from csp.tasks import store
from csp.tasks.base import (
    Instance,
    MysteryTask,
    ParseError,
    ReplayableTask,
    Scoring,
    Verdict,
    all_task_names,
    get_task,
)
from csp.tasks.mutation import mutations_of
from csp.tasks.offers import Bench, Drawing, PublishedReader

TASKS = all_task_names()


@cache
def frozen(name: str) -> tuple[Instance, ...]:
    """The task's frozen test split, read once per session."""
    return tuple(store.load_instances(name))


def per_tier(name: str) -> list[Instance]:
    """The first instance of every tier: the sample for the slower checks (mutations, replay, drawing)."""
    firsts: dict[int, Instance] = {}
    for instance in frozen(name):
        firsts.setdefault(instance.tier, instance)
    return list(firsts.values())


def reference_plan(name: str, instance: Instance):
    """The parsed reference answer of an instance."""
    assert instance.reference is not None, instance.id
    plan = get_task(name).parse(instance.reference.answer)
    assert not isinstance(plan, ParseError), (instance.id, plan.message)
    return plan


@pytest.mark.parametrize("name", TASKS)
def test_generation_is_deterministic_and_reproduces_the_frozen_instance(name) -> None:
    # Tier 1, the seed of its first frozen instance: the same draw twice, and the frozen problem again.
    # References are left out: freezing computes them (with wall-clock seconds), generation need not.
    task, spec = get_task(name), store.load_spec(name)
    first = per_tier(name)[0]
    assert first.tier == 1
    drawn = [task.generate(spec, 1, first.seed, first.id).model_dump_json(exclude={"reference"}) for _ in range(2)]
    assert drawn[0] == drawn[1]
    assert drawn[0] == first.model_dump_json(exclude={"reference"})


@pytest.mark.parametrize("name", TASKS)
def test_every_stored_reference_is_valid_in_both_scorings_at_its_stored_cost(name) -> None:
    # The full frozen split: all tasks together take a few seconds. A plan strict accepts is one the
    # released checkers' leniencies accept too, so `paper` must take every reference at the same cost.
    task = get_task(name)
    for instance in frozen(name):
        reference = instance.reference
        assert reference is not None, instance.id
        assert reference.lower_bound <= reference.cost, instance.id
        for scoring in Scoring:
            verdict = task.check(instance, reference.answer, scoring)
            assert verdict.valid, (instance.id, scoring, verdict.code, verdict.message)
            assert verdict.metrics["cost"] == reference.cost, (instance.id, scoring)


def _located_as_stated(verdict: Verdict, step: int | None, robot: str | None, time: float | None) -> bool:
    return ((step is None or verdict.step == step) and (robot is None or verdict.robot == robot)
            and (time is None or verdict.time == pytest.approx(time, abs=1e-9)))


@pytest.mark.parametrize("name", TASKS)
def test_canonical_mutations_are_rejected_with_their_rule_codes_and_locations(name) -> None:
    task = get_task(name)
    assert task.offers.mutations is not None, f"{name}: the family declares no canonical mutations (offers.mutations)"
    codes: set[str] = set()
    for instance in per_tier(name):
        mutations = mutations_of(task, instance, reference_plan(name, instance))
        assert mutations, instance.id
        for mutation in mutations:
            verdict = task.check(instance, mutation.answer, Scoring.STRICT)
            assert (verdict.valid, verdict.code) == (False, mutation.code), (instance.id, mutation.what, verdict.message)
            assert _located_as_stated(verdict, mutation.step, mutation.robot, mutation.time), (
                instance.id, mutation.what, verdict.step, verdict.robot, verdict.time)
            codes.add(mutation.code)
    assert len(codes) >= 3, codes  # a family breaks several of its rules, not one


def _squeezed(text: str) -> str:
    return re.sub(r"\s+", "", text)


@pytest.mark.parametrize("name", TASKS)
def test_no_prompt_holds_its_reference_answer(name) -> None:
    # Neither as stored nor as the task itself would write it, whitespace aside.
    task = get_task(name)
    for instance in frozen(name):
        assert instance.reference is not None
        prompt = _squeezed(task.prompt(instance))
        written = task.format_answer(instance, reference_plan(name, instance))
        for answer in {instance.reference.answer, written}:
            assert _squeezed(answer) not in prompt, instance.id


DRAWABLE = [name for name in TASKS if get_task(name).offers.drawing is not None]
REPLAYABLE = [name for name in TASKS if isinstance(get_task(name), ReplayableTask)]


@pytest.mark.parametrize("name", sorted(set(TASKS) - set(DRAWABLE)))
def test_a_family_without_a_drawing_is_refused_in_one_line(name, tmp_path) -> None:
    instance = per_tier(name)[0]
    with pytest.raises(ValueError, match=rf"^task {name!r} has no renderer$"):
        render(name, instance, None, tmp_path / "none.png")
    assert not (tmp_path / "none.png").exists()


@pytest.mark.parametrize("name", DRAWABLE)
def test_drawing_works_for_a_reference_and_a_broken_answer(name, tmp_path) -> None:
    task = get_task(name)
    instance = per_tier(name)[-1]  # the largest tier draws the most
    assert instance.reference is not None
    answers = {"reference": instance.reference.answer}
    mutations = mutations_of(task, instance, reference_plan(name, instance))
    located = [m for m in mutations if m.step is not None or m.robot is not None]
    if located:  # a violation the drawing marks
        answers["broken"] = located[0].answer
    for label, answer in answers.items():
        out = render(name, instance, answer, tmp_path / f"{label}.png")
        with Image.open(out) as image:
            assert image.format == "PNG" and min(image.size) > 100, (label, image.size)


@pytest.mark.parametrize("name", REPLAYABLE)
def test_stepwise_replay_of_the_reference_reaches_the_goal(name) -> None:
    task = get_task(name)
    assert isinstance(task, ReplayableTask)
    # The two smallest tiers: a motion step re-checks every pair of robots over the plan so far, so a replay
    # grows fast with the tier (path_drones t5: 640 joint steps, ~40 s); the families' own tests go further.
    for instance in per_tier(name)[:2]:
        steps = task.plan_steps(instance, reference_plan(name, instance))
        state = task.initial_state(instance)
        for step in steps:
            state = task.apply_step(instance, state, step)
        assert task.is_goal(instance, state), instance.id
        verdict = task.check(instance, task.assemble(instance, steps), Scoring.STRICT)
        assert verdict.valid, (instance.id, verdict.code, verdict.message)
        assert instance.reference is not None
        # Step-wise answers are written at the answer format's precision: a motion waypoint's time to 1e-6 s,
        # so the cost may drift by that much per joint step (discrete costs are exact).
        assert verdict.metrics["cost"] == pytest.approx(instance.reference.cost, abs=1e-6 * len(steps)), instance.id


@pytest.mark.parametrize("name", TASKS)
def test_every_declared_module_keeps_the_protocol_of_its_slot(name) -> None:
    # A loader that returns the wrong module (or one missing a function) fails here, not at the first drawing.
    offers = get_task(name).offers
    for load, protocol in ((offers.drawing, Drawing), (offers.published, PublishedReader), (offers.bench, Bench)):
        if load is not None:
            assert isinstance(load(), protocol), (name, protocol.__name__)
    if offers.mutations is not None:
        assert callable(offers.mutations())


@pytest.mark.parametrize("name", TASKS)
def test_every_family_names_the_words_the_mystery_variant_renames(name) -> None:
    task, instance = get_task(name), per_tier(name)[0]
    assert isinstance(task, MysteryTask), f"{name}: declares no mystery vocabulary"
    words = task.mystery_vocabulary(instance)
    assert words and all(isinstance(word, str) and word for word in words), words


def test_a_verdict_recorded_before_it_had_a_robot_or_time_still_loads() -> None:
    # A results.jsonl line's verdict as written before the location fields existed.
    old = json.loads('{"valid": false, "code": "robot_collision", "message": "drone_1 (segment 2) and drone_2 come '
                     'closer than 0.1 m at t=3.250 s (least distance 0.080 m)", "step": 2, "metrics": {}}')
    verdict = Verdict.model_validate(old)
    assert (verdict.code, verdict.step, verdict.robot, verdict.time) == ("robot_collision", 2, None, None)


def test_motion_drawings_mark_a_violation_where_the_verdict_fields_put_it_not_its_message() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import to_rgba
    from matplotlib.patches import Circle

    from csp.geometry import position_at
    from csp.tasks.motion_drawing import draw
    from csp.tasks.motion_rules import MotionInstance, MotionPlan

    instance = per_tier("path_drones")[-1]
    plan = reference_plan("path_drones", instance)
    assert isinstance(instance, MotionInstance) and isinstance(plan, MotionPlan)
    robot = list(instance.robots)[-1]
    trajectory = plan.trajectories[robot]
    when = trajectory[-1][2] / 2
    # The message names another robot and another time: only the fields may place the mark.
    decoy = f"{next(iter(instance.robots))} at t=0.000 s"
    fig, ax = plt.subplots()
    draw(ax, instance, plan, Verdict.fail("robot_collision", decoy, step=0, robot=robot, time=when), None)
    marks = [p.center for p in ax.patches if isinstance(p, Circle) and p.get_edgecolor() == to_rgba("red")]
    plt.close(fig)
    assert marks == [pytest.approx(position_at(trajectory, when))]
