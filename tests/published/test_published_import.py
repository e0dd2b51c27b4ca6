"""The import command: counts, quirks and duplicates reported, deterministic files, the `published` split."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from csp.cli import tasks as cli
from csp.published.importer import import_published
from csp.tasks import store
from csp.tasks.base import Reference
from csp.tasks.freeze import better

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).parent / "fixtures" / "dataset_gather"
COUNTS = {"blocksworld": 2, "boxlift": 2, "boxnet": 2, "boxnet_v2": 3, "gridworld": 2}


def files(out: Path) -> dict[str, bytes]:
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in sorted(out.rglob("*.yaml"))}


def test_import_counts_duplicates_and_tiers(tmp_path):
    reports = {r.task: r for r in import_published(DATA, out_root=tmp_path, budget_s=5.0)}
    assert {t: r.written for t, r in reports.items()} == COUNTS
    assert reports["boxnet"].duplicates == [
        "pub_1_2_1 (BoxNet1_dataset/env_pg_state_1_2/pg_state1/pg_state1.json) duplicates pub_1_2_0 "
        "(BoxNet1_dataset/env_pg_state_1_2/pg_state0/pg_state0.json)"]
    assert reports["boxnet_v2"].per_tier == {6: 1, 7: 2} and 4 in reports["boxnet_v2"].empty_tiers
    assert reports["gridworld"].per_tier == {1: 1, 4: 1} and 3 in reports["gridworld"].empty_tiers
    assert all(not r.errors for r in reports.values())
    assert sorted(p.name for p in (tmp_path / "boxnet" / "published").iterdir()) == ["pub_1_2_0.yaml", "pub_2_2_0.yaml"]
    inst = store.read_instance(cli.get_task("boxlift"), tmp_path / "boxlift" / "published" / "pub_8_3_0.yaml")
    assert inst.reference is not None and inst.reference.proven and inst.reference.cost == 4


def test_importing_twice_gives_identical_files_and_keeps_references(tmp_path):
    import_published(DATA, out_root=tmp_path, budget_s=5.0)
    first = files(tmp_path)
    again = import_published(DATA, out_root=tmp_path, budget_s=0.01)  # a budget that would prove less
    assert files(tmp_path) == first
    assert all(r.solved == 0 and r.kept == r.written for r in again)


def test_a_stored_reference_is_kept_only_for_the_same_problem(tmp_path):
    import_published(DATA, out_root=tmp_path, tasks=["gridworld"], budget_s=5.0)
    path = tmp_path / "gridworld" / "published" / "pub_4x4_1.yaml"
    marked = path.read_text().replace("solver: ", "solver: kept-", 1)
    path.write_text(marked)
    import_published(DATA, out_root=tmp_path, tasks=["gridworld"], budget_s=5.0)
    assert path.read_text() == marked  # same problem: the stored reference stays
    other = marked.replace("start: C2,3", "start: C2,1")  # another problem, under the same id and a stale one
    path.write_text(other)
    (tmp_path / "gridworld" / "published" / "pub_old.yaml").write_text(other.replace("pub_4x4_1", "pub_old"))
    [report] = import_published(DATA, out_root=tmp_path, tasks=["gridworld"], budget_s=5.0)
    assert "kept-" not in path.read_text() and "start: C2,3" in path.read_text()
    assert report.solved == 1 and report.stale_removed == 1
    assert not (tmp_path / "gridworld" / "published" / "pub_old.yaml").exists()


def test_cli_prints_counts_and_reports_unreadable_files(tmp_path, capsys):
    data = tmp_path / "data"
    shutil.copytree(DATA, data)
    assert cli.main(["import-published", str(data), "--out-root", str(tmp_path / "out"), "--budget", "5"]) == 0
    out = capsys.readouterr().out
    for task, n in COUNTS.items():
        assert f"{task}: {n} instances" in out
    assert "duplicate dropped: pub_1_2_1" in out and "imported 11 instances into 5 tasks" in out
    broken = data / "BoxLift_dataset" / "BoxLift_8_3" / "BoxLift1"
    broken.mkdir()
    (broken / "BoxLift.json").write_text('{"boxes": [10, 20}')
    assert cli.main(["import-published", str(data), "--out-root", str(tmp_path / "out"), "--tasks", "boxlift"]) == 1
    out = capsys.readouterr().out
    assert "boxlift: 2 instances" in out and "unreadable: BoxLift_dataset/BoxLift_8_3/BoxLift1/BoxLift.json" in out


@pytest.mark.parametrize(("argv", "message"), [
    (["import-published", "/no/such/folder"], "published data folder not found"),
    (["import-published", str(DATA), "--tasks", "path_drones"], "no published format for path_drones"),
    (["import-published", str(DATA / "BoxLift_dataset")], "has no"),
    (["import-published", str(DATA), "--budget", "0"], "--budget must be positive"),
])
def test_cli_usage_errors_are_one_line(argv, message, capsys, tmp_path):
    assert cli.main([*argv, "--out-root", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def run_csp(tasks_dir: Path, out: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "CSP_TASKS_DIR": str(tasks_dir)}
    return subprocess.run([sys.executable, "-m", "csp", "+task=blocksworld", "split=published", "model=oracle", "n=2",
                           f"hydra.run.dir={out}", "runner.progress=false"],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)


def test_split_published_runs_after_import_and_says_how_to_import_before(tmp_path):
    tasks_dir = tmp_path / "tasks"
    tasks_dir.mkdir()
    shutil.copy(ROOT / "tasks" / "blocksworld.yaml", tasks_dir)
    missing = run_csp(tasks_dir, tmp_path / "run0")
    assert missing.returncode == 2
    assert missing.stderr.strip().count("\n") == 0 and "python -m csp.tasks import-published" in missing.stderr
    import_published(DATA, out_root=tasks_dir, tasks=["blocksworld"], budget_s=5.0)
    done = run_csp(tasks_dir, tmp_path / "run1")
    assert done.returncode == 0, done.stderr
    results = (tmp_path / "run1" / "results.jsonl").read_text().splitlines()
    assert len(results) == 2 and all('"split": "published"' in r or '"split":"published"' in r for r in results)


def test_a_solver_failure_is_reported_and_its_instance_left_out(tmp_path, monkeypatch):
    def broken(self, instance, budget_s=None):
        raise RuntimeError("no plan\nsecond line")

    monkeypatch.setattr(type(cli.get_task("gridworld")), "solve", broken)
    [report] = import_published(DATA, out_root=tmp_path, tasks=["gridworld"])
    assert report.written == 0 and len(report.errors) == 2
    assert report.errors[0] == "GridWorld1_dataset/gridworld_sample_4x4_1.json: no reference (RuntimeError: no plan)"


def test_refresh_unproven_replaces_only_weaker_references(tmp_path):
    import_published(DATA, out_root=tmp_path, tasks=["gridworld"], budget_s=5.0)
    path = tmp_path / "gridworld" / "published" / "pub_4x4_1.yaml"
    original = path.read_text()
    weak = original.replace("lower_bound: 13.0", "lower_bound: 1.0").replace("proven: true", "proven: false")
    assert weak != original
    path.write_text(weak)
    import_published(DATA, out_root=tmp_path, tasks=["gridworld"], budget_s=5.0)
    assert path.read_text() == weak  # kept: the same problem, and no refresh asked for
    [report] = import_published(DATA, out_root=tmp_path, tasks=["gridworld"], budget_s=5.0, refresh_unproven=True)
    assert "proven: true" in path.read_text() and report.solved == 1 and report.kept == 1


def test_better_prefers_a_proof_then_cost_then_bound():
    def ref(cost, bound, proven=False):
        return Reference(answer="", cost=cost, lower_bound=bound, bound_method="", proven=proven, solver="", seconds=0)

    assert better(ref(5, 5, True), ref(4, 3))
    assert better(ref(4, 3), ref(5, 3)) and better(ref(5, 4), ref(5, 3))
    assert not better(ref(5, 3), ref(5, 3)) and not better(ref(4, 3), ref(4, 4, True))
