"""Multirun sweeps with Hydra's basic launcher, the paper's experiment grids, and the guard that
keeps a resumed folder from mixing two runs' results."""

import itertools
import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from runner_support import settings_for

from csp.methods import method_names
from csp.report.build import write_report
from csp.run.compose import group_options
from csp.run.evaluation import Evaluation
from csp.run.labels import method_label
from csp.run.results import ResultRecord

ROOT = Path(__file__).resolve().parents[2]
EXPERIMENTS = ROOT / "conf" / "experiment"


def multirun(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "csp", "-m", *args, "runner.progress=false"], cwd=ROOT,
                          capture_output=True, text=True, timeout=600)


def jobs(sweep_dir: Path) -> dict[str, tuple[dict, list[ResultRecord]]]:
    """Each job folder's composed config and results."""
    found = {}
    for folder in sorted(p for p in sweep_dir.iterdir() if p.is_dir()):
        config = yaml.safe_load((folder / ".hydra" / "config.yaml").read_text())
        lines = (folder / "results.jsonl").read_text().splitlines()
        found[folder.name] = (config, [ResultRecord.model_validate_json(line) for line in lines])
    return found


def test_sweep_over_tasks_and_rounds_runs_every_combination(tmp_path):
    proc = multirun("+task=blocksworld,gridworld", "method.max_rounds=1,2", "model=oracle", "n=1",
                    f"hydra.sweep.dir={tmp_path}")
    assert proc.returncode == 0, proc.stderr
    found = jobs(tmp_path)
    combos = sorted((c["task"]["name"], c["method"]["max_rounds"]) for c, _ in found.values())
    assert combos == [("blocksworld", 1), ("blocksworld", 2), ("gridworld", 1), ("gridworld", 2)]
    for config, records in found.values():
        [record] = records
        assert record.task == config["task"]["name"] and record.success_strict
        # One round is TaskLLM alone; with two, CheckLLM and SteerLLM run after the first.
        assert record.lm_calls == (1 if config["method"]["max_rounds"] == 1 else 3)


def test_experiment_grid_is_swept_and_command_line_narrows_it(tmp_path):
    proc = multirun("experiment=rounds_sweep", "model=oracle", "n=1", "+task=gridworld", "method.max_rounds=1,3",
                    f"hydra.sweep.dir={tmp_path}")
    assert proc.returncode == 0, proc.stderr
    found = jobs(tmp_path)
    assert sorted(c["method"]["max_rounds"] for c, _ in found.values()) == [1, 3]
    assert all(c["model"]["id"] == "oracle" and c["task"]["name"] == "gridworld" for c, _ in found.values())


def sweep_params(name: str) -> dict[str, list[str]]:
    params = yaml.safe_load((EXPERIMENTS / f"{name}.yaml").read_text())["hydra"]["sweeper"]["params"]
    return {key: [v.strip() for v in str(value).split(",")] for key, value in params.items()}


@pytest.mark.parametrize("name", ["paper_table1", "rounds_sweep", "complexity_scaling", "ablations"])
def test_experiment_grids_name_real_tasks_methods_and_models(name):
    params = sweep_params(name)
    assert set(params["+task"]) <= set(group_options("task"))
    assert set(params["method"]) <= set(method_names())
    assert set(params["model"]) <= set(group_options("model"))


def test_paper_grids_have_the_papers_shape():
    table = sweep_params("paper_table1")
    assert len(table["+task"]) == 7 and len(table["method"]) == 6 and table["model"] == ["gpt4o"]
    assert sweep_params("rounds_sweep")["method.max_rounds"] == ["1", "2", "3", "4", "5"]


def test_resuming_a_folder_with_other_settings_is_refused(tmp_path):
    Evaluation(settings_for("+task=gridworld", "method.max_rounds=1"), tmp_path)
    Evaluation(settings_for("+task=gridworld", "method.max_rounds=1", "n=2", "runner.concurrency=2"), tmp_path)
    with pytest.raises(ValueError, match=r"another run \(method.max_rounds: 1 there, 2 now\)"):
        Evaluation(settings_for("+task=gridworld", "method.max_rounds=2"), tmp_path)
    assert json.loads((tmp_path / "run.json").read_text())["method"]["max_rounds"] == 1


def grid_labels(name: str) -> list[str]:
    """The method label of every cell of an experiment's grid (one task), composed as the sweep composes it."""
    params = {k: v for k, v in sweep_params(name).items() if k.startswith("method")}
    labels = []
    for values in itertools.product(*params.values()):
        overrides = [f"{key}={value}" for key, value in zip(params, values, strict=True)]
        labels.append(method_label(settings_for("+task=gridworld", "model=oracle", *overrides).method.params()))
    return labels


def test_every_cell_of_an_experiment_grid_has_its_own_method_label():
    assert sorted(grid_labels("ablations")) == ["csp", "csp[use_checker=false,use_complexity=false]",
                                                "csp_no_checker", "csp_no_complexity"]
    assert sorted(grid_labels("rounds_sweep")) == ["csp", *(f"csp[max_rounds={n}]" for n in (1, 2, 4, 5))]
    # Table I's cells are the paper's methods exactly, so the published numbers line up with them.
    assert grid_labels("paper_table1") == sweep_params("paper_table1")["method"]


def test_the_ablations_sweep_reports_one_column_per_cell_and_keeps_the_oracle_apart(tmp_path):
    proc = multirun("experiment=ablations", "model=oracle", "n=1", "+task=gridworld", f"hydra.sweep.dir={tmp_path}")
    assert proc.returncode == 0, proc.stderr
    labels = sorted(records[0].method_label for _, records in jobs(tmp_path).values())
    assert len(set(labels)) == 4 and all(r.is_oracle for _, rs in jobs(tmp_path).values() for r in rs)
    write_report([tmp_path], tmp_path / "report", draw_plans=False)
    text = (tmp_path / "report" / "report.md").read_text()
    assert "No LLM runs among the inputs." in text
    header = next(line for line in text.split("## Oracle runs")[1].splitlines() if line.startswith("| task |"))
    assert sorted(c.strip() for c in header.strip("|").split("|")[1:]) == labels
