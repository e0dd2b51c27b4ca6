"""`python -m csp +task=<each discrete task> model=oracle n=3` end to end: every instance solved,
every output file present and well-formed, and the oracle named as such."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from csp.run.results import ResultRecord
from csp.tasks.base import ClosedLoopTask, get_task, task_names

ROOT = Path(__file__).resolve().parents[2]
# The built-in discrete tasks: plans are action lists judged as written (no timed motion, no closed loop).
DISCRETE = [t for t in task_names() if not get_task(t).motion and not isinstance(get_task(t), ClosedLoopTask)]


@pytest.mark.parametrize("task", DISCRETE)
def test_oracle_run_solves_every_instance_and_writes_every_file(task, tmp_path):
    proc = subprocess.run([sys.executable, "-m", "csp", f"+task={task}", "model=oracle", "n=3",
                           f"hydra.run.dir={tmp_path}", "runner.progress=false"],
                          cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    records = [ResultRecord.model_validate_json(line) for line in (tmp_path / "results.jsonl").read_text().splitlines()]
    assert len(records) == 3 and len({r.instance_id for r in records}) == 3
    for record in records:
        assert record.success_strict and record.success_paper, record.strict
        assert record.is_oracle and record.model == "oracle"
        assert record.ratio == pytest.approx(1.0)
        assert record.rounds == 1 and record.stop_reason == "returned"
        transcript = json.loads((tmp_path / "transcripts" / f"{record.instance_id}.json").read_text())
        assert transcript["is_oracle"] and [c["role"] for c in transcript["calls"]] == ["task", "check", "steer"]
        assert transcript["trace"][0]["data"]["execution"]["exit_code"] == 0
    config = yaml.safe_load((tmp_path / ".hydra" / "config.yaml").read_text())
    assert config["task"]["name"] == task and config["model"]["provider"] == "oracle"
    summary = (tmp_path / "summary.md").read_text()
    assert "oracle" in summary and "3 (100.0%)" in summary
    assert "3 (100.0%)" in proc.stdout  # the summary table is printed at the end
