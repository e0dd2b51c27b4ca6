"""A `python -m csp` run folder as an inspect log: samples with prompt, calls and the bridge's score; an
infrastructure fault an errored sample without a score; accuracy and stderr overall and by tier."""

from __future__ import annotations

import shutil

import pytest

pytest.importorskip("inspect_ai", reason="the inspect_ai bridge needs the csp[inspect] extra")

from inspect_ai.log import read_eval_log  # noqa: E402

from csp.faults import Fault  # noqa: E402
from csp.integrations.inspect_ai.__main__ import main  # noqa: E402
from csp.run.compose import compose_settings  # noqa: E402
from csp.run.evaluation import Evaluation  # noqa: E402
from csp.run.results import RESULTS_FILE  # noqa: E402
from csp.tasks.base import Verdict  # noqa: E402


@pytest.fixture(scope="module")
def oracle_run(tmp_path_factory):
    """A `python -m csp` run folder: the CSP loop answered by the oracle on two instances of two tiers."""
    run = tmp_path_factory.mktemp("run")
    settings = compose_settings("+task=gridworld", "model=oracle", "ids=[t1_00,t2_00]", "method.max_rounds=2",
                                "runner.progress=false")
    # In instance order: the run returns records as instances finish, which concurrency may reorder.
    return run, sorted(Evaluation(settings, run, echo=lambda _: None).run(), key=lambda r: r.instance_id)


def _log_of(run, tmp_path):
    assert main(["log", str(run), "--log-dir", str(tmp_path / "logs")]) == 0
    [path] = (tmp_path / "logs").glob("*.eval")
    return read_eval_log(str(path))


def test_an_oracle_run_reads_back_as_inspect_shows_it(oracle_run, tmp_path, capsys):
    run, records = oracle_run
    log = _log_of(run, tmp_path)
    assert "inspect view --log-dir" in capsys.readouterr().out
    assert log.eval.model == "csp/oracle" and log.eval.metadata["method_label"] == records[0].method_label
    assert [s.id for s in log.samples] == ["t1_00", "t2_00"]
    for sample, record in zip(log.samples, records, strict=True):
        assert sample.scores["csp_scorer"].value == {"strict": "C", "paper": "C"}
        assert sample.input.startswith("A robot moves on a grid")
        assert len(sample.messages) == 1 + record.lm_calls and sample.messages[1].text.startswith("[task] ")
    strict = {k: m.value for k, m in log.results.scores[0].metrics.items()}
    assert strict == {"accuracy": 1.0, "stderr": 0.0, "grouped_tier1_accuracy": 1.0, "grouped_tier1_stderr": 0.0,
                      "grouped_tier2_accuracy": 1.0, "grouped_tier2_stderr": 0.0}


def test_an_infrastructure_fault_is_an_error_not_a_score(oracle_run, tmp_path):
    run, records = oracle_run
    # The same folder, with the second instance's last attempt ended by a provider outage.
    faulted = tmp_path / "faulted"
    shutil.copytree(run, faulted)
    outage = Fault(kind="infrastructure", reason="server_error", message="the provider answered 503", status=503)
    failed = Verdict.fail("server_error", outage.message)
    lines = [records[0], records[1].model_copy(update={"fault": outage, "strict": failed, "paper": failed,
                                                       "success_strict": False, "success_paper": False})]
    (faulted / RESULTS_FILE).write_text("".join(r.model_dump_json() + "\n" for r in lines))
    log = _log_of(faulted, tmp_path)
    scored, errored = log.samples
    assert scored.scores["csp_scorer"].value["strict"] == "C"
    assert not errored.scores and "infrastructure fault (server_error)" in errored.error.message
    assert log.results.completed_samples == 1 and log.results.scores[0].metrics["accuracy"].value == 1.0


def test_a_folder_without_results_is_one_line(tmp_path, capsys):
    assert main(["log", str(tmp_path)]) == 2
    assert capsys.readouterr().err.strip().startswith(f"error: {tmp_path}: no results in")
