"""Distinct up to symmetry: a renaming of colours, agents or blocks keeps an instance's symmetry key,
a different problem changes it, and the generators reject renamed repeats."""

from __future__ import annotations

import random

import pytest

from csp.tasks.base import Instance, get_task, task_names
from csp.tasks.store import SpecError, generate_instances, instances_dir, load_instances, load_spec


def rename_boxnet(inst: Instance, rng: random.Random) -> Instance:
    colours = list(inst.boxes)
    perm = dict(zip(colours, rng.sample(colours, len(colours)), strict=True))
    return inst.model_copy(update={"boxes": {perm[c]: p for c, p in inst.boxes.items()},
                                   "targets": {perm[c]: p for c, p in inst.targets.items()}})


def rename_boxnet_v2(inst: Instance, rng: random.Random) -> Instance:
    names = list(inst.initial)
    perm = dict(zip(names, rng.sample(names, len(names)), strict=True))
    order = sorted(names, key=lambda b: perm[b])
    return inst.model_copy(update={"initial": {perm[b]: inst.initial[b] for b in order},
                                   "goal": {perm[b]: inst.goal[b] for b in order}})


def rename_boxlift(inst: Instance, rng: random.Random) -> Instance:
    return inst.model_copy(update={"boxes": rng.sample(inst.boxes, len(inst.boxes)),
                                   "lifters": rng.sample(inst.lifters, len(inst.lifters))})


def rename_gridworld(inst: Instance, rng: random.Random) -> Instance:
    return inst.model_copy(update={"goals": rng.sample(inst.goals, len(inst.goals)),
                                   "obstacles": rng.sample(inst.obstacles, len(inst.obstacles))})


def rename_blocksworld(inst: Instance, rng: random.Random) -> Instance:
    blocks = [b for s in inst.initial for b in s]
    perm = dict(zip(blocks, rng.sample(blocks, len(blocks)), strict=True))
    return inst.model_copy(update={"initial": [[perm[b] for b in s] for s in inst.initial],
                                   "goal": [[perm[b] for b in s] for s in inst.goal]})


def rename_shape_formation(inst: Instance, rng: random.Random) -> Instance:
    colours = [s.color for s in inst.shapes]
    perm = dict(zip(colours, rng.sample(colours, len(colours)), strict=True))
    items = list(inst.boxes.items())
    rng.shuffle(items)
    boxes = {f"box_{k}": b.model_copy(update={"color": perm[b.color]}) for k, (_n, b) in enumerate(items)}
    bowls = list(inst.bowls.values())
    rng.shuffle(bowls)
    shapes = [s.model_copy(update={"color": perm[s.color]}) for s in inst.shapes]
    rng.shuffle(shapes)
    return inst.model_copy(update={"boxes": boxes, "bowls": {f"b{k}": b for k, b in enumerate(bowls)}, "shapes": shapes})


def rename_motion(inst: Instance, rng: random.Random) -> Instance:
    robots = list(inst.robots.values())
    rng.shuffle(robots)
    obstacles = list(inst.obstacles.values())
    rng.shuffle(obstacles)
    return inst.model_copy(update={"robots": {f"r{k}": r for k, r in enumerate(robots)},
                                   "obstacles": {f"o{k}": o for k, o in enumerate(obstacles)}})


def rename_boxnet3d(inst: Instance, rng: random.Random) -> Instance:
    colours = sorted({b.color for b in inst.boxes.values()})
    perm = dict(zip(colours, rng.sample(colours, len(colours)), strict=True))
    items = list(inst.boxes.values())
    rng.shuffle(items)
    return inst.model_copy(update={
        "boxes": {f"box{k}": b.model_copy(update={"color": perm[b.color]}) for k, b in enumerate(items)},
        "bowls": {f"bowl{k}": w.model_copy(update={"color": perm[w.color]})
                  for k, w in enumerate(inst.bowls.values())}})


RENAMINGS = {"path_racecars": rename_motion, "path_drones": rename_motion, "boxnet3d": rename_boxnet3d,
             "boxnet": rename_boxnet, "boxnet_v2": rename_boxnet_v2, "boxlift": rename_boxlift,
             "gridworld": rename_gridworld, "blocksworld": rename_blocksworld,
             "shape_formation": rename_shape_formation}


@pytest.mark.parametrize("name", sorted(RENAMINGS))
def test_a_renamed_instance_keeps_its_key_and_another_problem_does_not(name):
    task, rng = get_task(name), random.Random(7)
    instances = load_instances(name)
    changed = 0
    for inst in instances[::17]:
        renamed = RENAMINGS[name](inst, rng)
        changed += renamed.content_key() != inst.content_key()
        assert task.symmetry_key(renamed) == task.symmetry_key(inst), inst.id
    assert changed >= 3  # the renamings really rename: the plain content key tells them apart
    keys = {task.symmetry_key(i) for i in instances}
    assert len(keys) == len(instances)  # the frozen set holds no renamed repeat


def test_every_frozen_set_is_distinct_up_to_symmetry():
    frozen = [name for name in task_names() if instances_dir(name).is_dir()]
    assert {"boxnet", "blocksworld", "shape_formation", "path_drones"} <= set(frozen)
    for name in frozen:
        task = get_task(name)
        instances = load_instances(name)
        assert len({task.symmetry_key(i) for i in instances}) == len(instances), name


def test_the_generator_rejects_renamed_repeats():
    # BoxNet tier 1 (1 x 2 grid, three colours) has exactly 20 problems up to colour renaming: 20
    # instances exist, a 21st does not, although colourings of the same problem are plentiful.
    task, spec = get_task("boxnet"), load_spec("boxnet")
    tier1 = spec.model_copy(update={"tiers": spec.tiers[:1], "max_attempts_per_instance": 300})
    assert len(list(generate_instances(task, tier1.model_copy(update={"per_tier": 20})))) == 20
    with pytest.raises(SpecError, match="tier 1: no acceptable instance"):
        list(generate_instances(task, tier1.model_copy(update={"per_tier": 21})))


def test_train_and_dev_never_repeat_a_test_problem_and_end_a_tier_that_has_none_left():
    task = get_task("boxnet")
    test_keys = {task.symmetry_key(i) for i in load_instances("boxnet")}
    train = load_instances("boxnet", "train")
    assert not test_keys & {task.symmetry_key(i) for i in train}
    assert not [i for i in train if i.tier == 1]  # all 20 tier-1 problems are test problems
    assert len([i for i in train if i.tier == 2]) == load_spec("boxnet").splits["train"].per_tier
