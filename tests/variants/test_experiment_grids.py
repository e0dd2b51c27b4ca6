"""experiment=toolkit and experiment=mystery: the grids the issue asks for, over every registered task."""

from pathlib import Path

import yaml

from csp.methods import method_names
from csp.tasks.base import task_names

EXPERIMENTS = Path(__file__).resolve().parents[2] / "conf" / "experiment"


def params(name):
    values = yaml.safe_load((EXPERIMENTS / f"{name}.yaml").read_text())["hydra"]["sweeper"]["params"]
    return {key: [v.strip() for v in str(value).split(",")] for key, value in values.items()}


def test_toolkit_grid_is_both_methods_with_and_without_the_toolkit_on_every_task():
    grid = params("toolkit")
    assert sorted(grid["+task"]) == task_names()
    assert sorted(grid["method"]) == ["code_answer", "code_answer_toolkit", "csp", "csp_toolkit"]
    assert set(grid["method"]) <= set(method_names())


def test_mystery_grid_is_csp_and_code_answer_plain_and_mystery_on_every_task():
    grid = params("mystery")
    assert sorted(grid["+task"]) == task_names()
    assert sorted(grid["method"]) == ["code_answer", "csp"] and sorted(grid["variant"]) == ["mystery", "plain"]
    subdir = yaml.safe_load((EXPERIMENTS / "mystery.yaml").read_text())["hydra"]["sweep"]["subdir"]
    assert "${variant}" in subdir  # plain and mystery cells get folders that say which they are
