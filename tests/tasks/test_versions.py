"""Benchmark versions: every spec carries one, every result line records it with a hash of the
instance set, and neither a resumed run nor a report mixes two versions."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from csp.report.load import ReportError, load_runs
from csp.run.evaluation import Evaluation
from csp.run.identity import check_same_run
from csp.run.results import BenchmarkId, ResultRecord, ResultsFile
from csp.tasks.base import Verdict, task_names
from csp.tasks.store import SpecError, benchmark_id, instances_hash, load_instances, load_spec, tasks_root
from csp.testing.settings import settings_for


def record(iid: str, version: int | None, digest: str | None, task: str = "gridworld") -> ResultRecord:
    ok = Verdict.ok(cost=1.0)
    return ResultRecord(instance_id=iid, task=task, tier=1, split="test", method="csp", model="m", is_oracle=False,
                        strict=ok, paper=ok, success_strict=True, success_paper=True,
                        benchmark_version=version, instances_hash=digest)


@pytest.fixture
def gridworld_tasks(tmp_path, monkeypatch) -> Path:
    """A copy of the gridworld spec and instances, as the tasks folder."""
    root = tmp_path / "tasks"
    root.mkdir()
    shutil.copy(tasks_root() / "gridworld.yaml", root / "gridworld.yaml")
    shutil.copytree(tasks_root() / "gridworld" / "instances", root / "gridworld" / "instances")
    monkeypatch.setenv("CSP_TASKS_DIR", str(root))
    return root


def bump(root: Path, version: int) -> None:
    spec = root / "gridworld.yaml"
    text = spec.read_text()
    old = load_spec("gridworld").version
    spec.write_text(text.replace(f"\nversion: {old}\n", f"\nversion: {version}\n", 1))
    assert load_spec("gridworld").version == version


def test_every_spec_carries_a_version():
    for name in task_names():
        assert load_spec(name).version >= 1, name


def test_a_spec_without_a_version_is_refused_in_one_line(gridworld_tasks):
    spec = gridworld_tasks / "gridworld.yaml"
    spec.write_text("\n".join(line for line in spec.read_text().splitlines() if not line.startswith("version:")))
    with pytest.raises(SpecError, match=r"version: Field required") as info:
        load_spec("gridworld")
    assert "\n" not in str(info.value)


def test_instances_hash_follows_the_set_not_its_order():
    instances = load_instances("gridworld")[:5]
    digest = instances_hash(instances)
    assert digest == instances_hash(list(reversed(instances)))
    changed = [instances[0].model_copy(update={"start": instances[1].start}), *instances[1:]]
    assert instances_hash(changed) != digest
    assert instances_hash(instances[:4]) != digest


def test_result_lines_record_version_and_hash_and_resuming_another_version_is_refused(gridworld_tasks):
    out = gridworld_tasks.parent / "run"
    run = Evaluation(settings_for("+task=gridworld", "model=oracle", "method.max_rounds=1", "ids=[t1_00]",
                              "runner.progress=false"), out, echo=lambda _m: None)
    [rec] = run.run()
    expected = benchmark_id("gridworld", load_instances("gridworld"))
    assert (rec.benchmark_version, rec.instances_hash) == (expected.version, expected.instances_hash)
    assert json.loads((out / "run.json").read_text())["benchmark"]["version"] == expected.version
    bump(gridworld_tasks, expected.version + 1)
    with pytest.raises(ValueError) as info:
        Evaluation(settings_for("+task=gridworld", "model=oracle", "method.max_rounds=1", "ids=[t1_00]",
                            "runner.progress=false"), out)
    message = str(info.value)
    assert "\n" not in message
    assert f"benchmark version {expected.version} " in message and f"benchmark version {expected.version + 1} " in message


def test_results_lines_of_another_version_are_refused_even_without_run_json(tmp_path):
    new = BenchmarkId(task="gridworld", version=2, instances_hash="b" * 16)
    ResultsFile(tmp_path / "results.jsonl").append(record("t1_00", 1, "a" * 16))
    with pytest.raises(ValueError, match=r"version 1 \(instances a+\), this run is the gridworld benchmark "
                                         r"version 2 \(instances b+\)"):
        check_same_run(tmp_path, settings_for("+task=gridworld", "model=oracle"), new)
    other = tmp_path / "legacy"
    ResultsFile(other / "results.jsonl").append(record("t1_00", None, None))
    with pytest.raises(ValueError, match=r"unknown version .* this run is the gridworld benchmark version 2"):
        check_same_run(other, settings_for("+task=gridworld", "model=oracle"), new)


def test_a_report_refuses_to_mix_versions_naming_both(tmp_path):
    ResultsFile(tmp_path / "a" / "results.jsonl").append(record("t1_00", 1, "a" * 16))
    ResultsFile(tmp_path / "b" / "results.jsonl").append(record("t1_01", 2, "b" * 16))
    with pytest.raises(ReportError) as info:
        load_runs([tmp_path])
    message = str(info.value)
    assert "\n" not in message and "version 1 (instances aaaa" in message and "version 2 (instances bbbb" in message
    # Same version, another instance set (a regenerated test split): refused as well.
    ResultsFile(tmp_path / "b" / "results.jsonl").path.unlink()
    ResultsFile(tmp_path / "b" / "results.jsonl").append(record("t1_01", 1, "c" * 16))
    with pytest.raises(ReportError, match="instances cccc"):
        load_runs([tmp_path])
    # Other tasks may be at other versions.
    shutil.rmtree(tmp_path / "b")
    ResultsFile(tmp_path / "c" / "results.jsonl").append(record("t1_01", 3, "d" * 16, task="blocksworld"))
    assert len(load_runs([tmp_path])) == 2
