"""The registry and the contract's shape: one task object per name, the interfaces each family declares,
typed tiers and limits checked as the spec loads, and the one freeze that writes instance sets."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import yaml
from pydantic import ValidationError

from csp.tasks import store
from csp.tasks.base import (
    ClosedLoopTask,
    FamilyOffers,
    NoLimits,
    ReplayableTask,
    StepwiseTask,
    Task,
    TaskSpec,
    UnknownTask,
    all_task_names,
    get_task,
    offered,
    task_names,
    validate_spec,
)
from csp.tasks.freeze import freeze, read_frozen


def test_get_task_returns_one_object_per_name():
    for name in all_task_names():
        assert get_task(name) is get_task(name), name


def test_an_unknown_name_lists_the_known_ones():
    with pytest.raises(UnknownTask, match="unknown task 'no_such_task'; known tasks: .*blocksworld"):
        get_task("no_such_task")


@pytest.mark.parametrize("name", all_task_names())
def test_every_task_declares_its_metadata_and_spec_models(name):
    task = get_task(name)
    assert isinstance(task, Task)
    assert task.title and task.title != name
    spec = store.load_spec(name)
    assert all(isinstance(tier, task.tier_model) for tier in spec.tiers)
    assert isinstance(spec.limits, task.limits_model)
    if isinstance(task, StepwiseTask):
        assert task.step_limit > 0


def test_the_interfaces_are_what_each_family_offers():
    names = set(task_names())
    stepwise = {n for n in names if isinstance(get_task(n), StepwiseTask)}
    replayable = {n for n in names if isinstance(get_task(n), ReplayableTask)}
    assert stepwise == names  # every built-in family plans step by step
    assert replayable == names - {"boxnet3d"}  # boxnet3d cannot cut a plan into steps
    assert isinstance(get_task("boxnet3d"), ClosedLoopTask)
    assert not any(isinstance(get_task(n), ClosedLoopTask) for n in names - {"boxnet3d"})
    assert {n for n in names if get_task(n).motion} == {"path_racecars", "path_drones", "shape_formation"}
    assert not hasattr(Task, "initial_state")  # the core no longer carries the step-wise stubs


def test_the_step_limits_are_the_ones_the_stepwise_methods_used():
    limits = {n: get_task(n).step_limit for n in task_names()}
    assert limits == {"blocksworld": 40, "boxlift": 20, "boxnet": 40, "boxnet3d": 50, "boxnet_v2": 40,
                      "gridworld": 60, "path_drones": 30, "path_racecars": 30, "shape_formation": 30}


def _spec_with(tmp_path, name, change):
    data = yaml.safe_load(store.spec_path(name).read_text())
    change(data)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_a_misspelt_tier_parameter_stops_the_spec_load_naming_task_tier_and_field(tmp_path):
    def misspell(data):
        data["tiers"][2] = {"rows": 2, "colls": 3}

    with pytest.raises(store.SpecError, match="task boxnet tier 3: cols: Field required"):
        store.load_spec("boxnet", _spec_with(tmp_path, "boxnet", misspell))


def test_an_unread_limit_stops_the_spec_load(tmp_path):
    def add(data):
        data["limits"] = {"goal_stacks": 3, "offline_seconds": 600}

    with pytest.raises(store.SpecError, match="task blocksworld limits: offline_seconds: Extra inputs"):
        store.load_spec("blocksworld", _spec_with(tmp_path, "blocksworld", add))


def test_a_family_without_limits_accepts_none():
    assert isinstance(store.load_spec("boxnet").limits, NoLimits)


def test_generators_attach_no_reference():
    for name in ("blocksworld", "boxnet", "gridworld", "path_racecars"):
        spec = store.load_spec(name)
        first = next(store.generate_instances(get_task(name), spec.model_copy(update={"per_tier": 1})))
        assert first.reference is None, name


def test_freeze_keeps_stored_references_and_solves_the_rest(tmp_path):
    task = get_task("gridworld")
    frozen = store.instances_dir("gridworld")
    directory = tmp_path / "instances"
    shutil.copytree(frozen, directory)
    stored = read_frozen(task, directory)
    chosen = [stored["t1_00"], stored["t1_01"]]
    (directory / "t1_01.yaml").unlink()  # its reference must be solved again
    report = freeze(task, [i.model_copy(update={"reference": None}) for i in chosen], directory)
    assert (report.kept, report.solved, report.errors) == (1, 1, [])
    assert report.stale_removed == len(stored) - 2
    assert sorted(p.name for p in directory.iterdir()) == ["t1_00.yaml", "t1_01.yaml"]
    assert (directory / "t1_00.yaml").read_bytes() == (frozen / "t1_00.yaml").read_bytes()
    again = read_frozen(task, directory)["t1_01"].reference
    assert again is not None and again.cost == stored["t1_01"].reference.cost


def test_freeze_does_not_write_an_instance_whose_reference_fails(tmp_path, monkeypatch):
    task = get_task("gridworld")
    inst = store.find_instance("gridworld", "t1_00").model_copy(update={"reference": None})
    broken = inst.model_copy()
    good = task.solve(inst)
    monkeypatch.setattr(type(task), "solve", lambda self, i, budget_s=None: good.model_copy(update={"answer": "C9,9"}))
    report = freeze(task, [broken], tmp_path)
    assert report.written == [] and report.errors and report.errors[0].startswith("t1_00: the reference plan fails")
    assert list(tmp_path.iterdir()) == []


def test_a_spec_is_typed_by_the_registry_and_refused_without_its_tasks_models():
    data = yaml.safe_load(store.spec_path("gridworld").read_text())
    spec = validate_spec(data)
    assert type(spec.tiers[0]) is get_task("gridworld").tier_model
    # The models module knows no task: validated on its own, the tiers would lose every parameter.
    with pytest.raises(ValidationError, match="validated with its task's parameter models"):
        TaskSpec.model_validate(data)
    with pytest.raises(UnknownTask):
        validate_spec({**data, "task": "no_such_task"})


def test_the_data_models_import_neither_the_contract_nor_the_registry():
    import ast

    import csp.tasks.models as models

    tree = ast.parse(Path(models.__file__).read_text())
    named = {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.module}
    named |= {alias.name for node in ast.walk(tree) if isinstance(node, ast.Import) for alias in node.names}
    assert not named & {"csp.tasks.contract", "csp.tasks.registry", "csp.tasks.base"}, named


def test_what_a_family_offers_is_what_it_declares_not_the_modules_its_package_holds(monkeypatch):
    from csp.report import render

    class Undeclared(type(get_task("gridworld"))):  # type: ignore[misc]  # gridworld's package still holds drawing.py
        offers = FamilyOffers()

    monkeypatch.setattr(render, "get_task", lambda name: Undeclared())
    with pytest.raises(ValueError, match="^task 'gridworld' has no renderer$"):
        render.drawer("gridworld")
    assert offered(Undeclared()) == [name for name in offered(get_task("gridworld")) if name in {
        "stepwise", "replay", "closed_loop", "mystery", "configure"}]
