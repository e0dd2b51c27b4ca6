"""Exactly-once results: a run killed with SIGKILL and restarted in the same folder has every
instance once, a partial line left by a crash is never read nor glued to the next record, and a
folder written before resumes."""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from runner_support import settings_for

from csp.run.evaluation import Evaluation
from csp.run.results import ResultRecord, ResultsFile
from csp.tasks.base import Verdict
from csp.testing.fake_openai import FakeOpenAIServer, oracle_responder

ROOT = Path(__file__).resolve().parents[2]
IDS = [f"t1_{i:02d}" for i in range(6)]


def start_run(server: FakeOpenAIServer, out: Path) -> subprocess.Popen:
    args = ["+task=gridworld", "model=local", f"model.api_base={server.base_url}", "model.name=openai/test-model",
            "model.cache=false", f"ids=[{','.join(IDS)}]", "method.max_rounds=1", "runner.concurrency=2",
            "runner.progress=false", f"hydra.run.dir={out}"]
    # Its own session, so the kill reaches the run and every sandboxed program it started.
    return subprocess.Popen([sys.executable, "-m", "csp", *args], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def lines(out: Path) -> list[str]:
    path = out / "results.jsonl"
    return path.read_text().splitlines() if path.exists() else []


@pytest.mark.slow  # two runs of `python -m csp` in subprocesses: about a minute here
def test_killed_run_restarts_with_every_instance_exactly_once(tmp_path):
    with FakeOpenAIServer(oracle_responder("gridworld", delay_s=0.6)) as server:
        proc = start_run(server, tmp_path)
        deadline = time.monotonic() + 240
        while len(lines(tmp_path)) < 2 and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        assert proc.poll() is None, proc.communicate()[1]
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    before = lines(tmp_path)
    finished = [ResultRecord.model_validate_json(line).instance_id for line in before]
    assert 2 <= len(finished) < len(IDS)

    with FakeOpenAIServer(oracle_responder("gridworld")) as server:
        proc = start_run(server, tmp_path)
        _, err = proc.communicate(timeout=300)
        assert proc.returncode == 0, err
        assert f"resuming: {len(finished)} instances already finished, {len(IDS) - len(finished)} to go" in err
        assert len(server.requests) == len(IDS) - len(finished)  # one call per unfinished instance only
    records = [ResultRecord.model_validate_json(line) for line in lines(tmp_path)]  # no partial line
    assert sorted(r.instance_id for r in records) == IDS
    assert all(r.success_strict for r in records)
    assert [r.instance_id for r in records[:len(finished)]] == finished  # earlier lines untouched
    assert sorted(p.stem for p in (tmp_path / "transcripts").glob("*.json")) == IDS


def record(instance_id: str) -> ResultRecord:
    ok = Verdict.ok(cost=1.0)
    return ResultRecord(instance_id=instance_id, task="gridworld", tier=1, split="test", method="csp",
                        model="oracle", is_oracle=True, strict=ok, paper=ok, success_strict=True,
                        success_paper=True)


def test_partial_last_line_is_skipped_and_the_next_append_starts_fresh(tmp_path):
    results = ResultsFile(tmp_path / "results.jsonl")
    results.append(record("t1_00"))
    whole = record("t1_01").model_dump_json()
    with open(results.path, "a") as handle:
        handle.write(whole[: len(whole) // 2])  # what a kill in the middle of a write would leave
    assert results.finished_ids() == {"t1_00"}
    results.append(record("t1_01"))
    text = results.path.read_text().splitlines()
    assert len(text) == 3 and ResultRecord.model_validate_json(text[2]).instance_id == "t1_01"
    assert [r.instance_id for r in results.read()] == ["t1_00", "t1_01"]


def test_a_duplicated_line_counts_once(tmp_path):
    results = ResultsFile(tmp_path / "results.jsonl")
    results.append(record("t1_00"))
    results.append(record("t1_00"))
    assert [r.instance_id for r in results.read()] == ["t1_00"]


def test_a_folder_written_before_loads_and_resumes(tmp_path):
    # data/run_before: results.jsonl and run.json as the runner wrote them before its modules were split
    # (run.json without its isolation label, as folders from before labels were recorded, so any machine resumes it).
    shutil.copytree(Path(__file__).parent / "data" / "run_before", tmp_path, dirs_exist_ok=True)
    before = (tmp_path / "results.jsonl").read_text()
    messages: list[str] = []
    # Written when each role's request stood alone: that layout resumes it, the conversation layout does not.
    with pytest.raises(Exception, match="history"):
        Evaluation(settings_for("+task=gridworld", "model=oracle", "n=3", "runner.progress=false"), tmp_path).run()
    records = Evaluation(settings_for("+task=gridworld", "model=oracle", "n=3", "runner.progress=false",
                                      "method.history=latest"), tmp_path, echo=messages.append).run()
    assert messages == ["resuming: 2 instances already finished, 1 to go"]
    assert [r.instance_id for r in records] == ["t1_00", "t1_01", "t1_02"] and all(r.success_strict for r in records)
    assert (tmp_path / "results.jsonl").read_text().startswith(before)  # the old lines stay as they were
