"""The Ray backend: workers rebuild the evaluator from settings, the driver writes the same results
as the thread backend, and the cluster-wide rate gate hands out evenly spaced slots."""

import tempfile

import pytest
from runner_support import settings_for

from csp.run.evaluate import InstanceOutcome
from csp.run.evaluation import Evaluation
from csp.run.limits import SlotGate
from csp.run.ray_backend import evaluate_remote

COMPARED = ("instance_id", "tier", "success_strict", "success_paper", "ratio", "rounds", "stop_reason", "lm_calls",
            "strict", "paper", "error")


def compared(records) -> list[dict]:
    return sorted((r.model_dump(include=set(COMPARED)) for r in records), key=lambda r: r["instance_id"])


def test_worker_path_needs_only_the_settings_as_json():
    settings = settings_for("+task=gridworld", "model=oracle", "ids=[t1_02]", "runner.progress=false")
    outcome = evaluate_remote(settings.model_dump_json(), "t1_02")
    record = outcome.record
    assert record.instance_id == "t1_02" and record.success_strict and record.is_oracle
    # What comes back from a worker survives the wire as data: it round-trips through JSON.
    assert InstanceOutcome.model_validate_json(outcome.model_dump_json()).record == record


def test_slot_gate_spaces_requests():
    gate = SlotGate(max_rpm=600)
    waits = [gate.wait_s() for _ in range(4)]
    assert waits[0] == pytest.approx(0, abs=0.01)
    assert [b - a for a, b in zip(waits, waits[1:], strict=False)] == pytest.approx([0.1] * 3, abs=0.01)


@pytest.mark.slow  # starting a local Ray instance takes half a minute on a small machine
def test_local_ray_run_gives_the_thread_backends_results(tmp_path):
    import ray  # the `dev` extra installs it: the backend is tested, not skipped

    common = ("+task=gridworld", "model=oracle", "n=4", "runner.progress=false")
    threads = Evaluation(settings_for(*common), tmp_path / "threads").run()
    # A fresh instance of our own: never a cluster this machine ran before (its address file may linger).
    # Its folder is short: Ray's socket paths inside it must stay under 108 bytes.
    with tempfile.TemporaryDirectory(prefix="ray", dir="/tmp") as session:
        ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False, _temp_dir=session)
        try:
            distributed = Evaluation(settings_for(*common, "runner.backend=ray"), tmp_path / "ray").run()
        finally:
            ray.shutdown()
    assert len(distributed) == 4 and all(r.success_strict for r in distributed)
    assert compared(distributed) == compared(threads)
    lines = (tmp_path / "ray" / "results.jsonl").read_text().splitlines()
    assert len(lines) == 4
    assert sorted(p.stem for p in (tmp_path / "ray" / "transcripts").glob("*.json")) == \
        sorted(r.instance_id for r in threads)
