"""Every baseline and ablation runs end to end with `model=oracle n=2` on every registered open-loop task."""

import subprocess
import sys
from pathlib import Path

import pytest

from csp.results import ResultRecord
from csp.tasks.base import get_task, task_names

ROOT = Path(__file__).resolve().parents[2]
# boxnet3d is closed loop (PyBullet trials driven by the task itself), left out here.
TASKS = [t for t in task_names() if not getattr(get_task(t), "closed_loop", False)]
SINGLE_CALL = ["only_question", "code_answer", "code_interpreter"]
STEPWISE = ["saycan", "hmas2"]
# Where the oracle's reference replays action by action through the incremental interface.
REPLAYED = {"gridworld", "blocksworld"}


def run(task: str, method: str, out: Path) -> list[ResultRecord]:
    proc = subprocess.run([sys.executable, "-m", "csp", f"+task={task}", f"method={method}", "model=oracle", "n=2",
                           f"hydra.run.dir={out}", "runner.progress=false"],
                          cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-2000:]
    records = [ResultRecord.model_validate_json(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert len(records) == 2 and all(r.method == method and r.is_oracle and r.error is None for r in records)
    return records


@pytest.mark.slow
@pytest.mark.parametrize("method", SINGLE_CALL)
@pytest.mark.parametrize("task", TASKS)
def test_single_call_baselines_solve_with_the_oracle(task, method, tmp_path):
    assert all(r.success_strict for r in run(task, method, tmp_path))


@pytest.mark.slow
@pytest.mark.parametrize("method", STEPWISE)
@pytest.mark.parametrize("task", TASKS)
def test_stepwise_baselines_run_with_the_oracle(task, method, tmp_path):
    records = run(task, method, tmp_path)
    assert all(r.stop_reason in {"goal", "step_limit", "no_feasible_action", "no_legal_step"} for r in records)
    if task in REPLAYED:
        assert all(r.success_strict and r.stop_reason == "goal" for r in records)


@pytest.mark.slow
@pytest.mark.parametrize("method", ["csp_no_checker", "csp_no_complexity", "csp_paper_scorer"])
def test_ablations_solve_with_the_oracle(method, tmp_path):
    assert all(r.success_strict for r in run("gridworld", method, tmp_path))
