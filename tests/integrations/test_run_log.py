"""A `python -m csp` run folder as an inspect log: samples with prompt, calls and the bridge's score; an
infrastructure fault an errored sample without a score; accuracy and stderr overall and by tier."""

from __future__ import annotations

import pytest

pytest.importorskip("inspect_ai", reason="the inspect_ai bridge needs the csp[inspect] extra")

from inspect_ai.log import read_eval_log  # noqa: E402

from csp.integrations.inspect_ai.__main__ import main  # noqa: E402
from csp.run.compose import compose_settings  # noqa: E402
from csp.run.evaluation import Evaluation  # noqa: E402
from csp.testing.fake_openai import FakeOpenAIServer, Reply  # noqa: E402


def test_an_oracle_run_reads_back_as_inspect_shows_it(tmp_path, capsys):
    run = tmp_path / "run"
    settings = compose_settings("+task=gridworld", "model=oracle", "ids=[t1_00,t2_00]", "method.max_rounds=2",
                                "runner.progress=false")
    records = Evaluation(settings, run, echo=lambda _: None).run()
    assert main(["log", str(run), "--log-dir", str(tmp_path / "logs")]) == 0
    assert "inspect view --log-dir" in capsys.readouterr().out
    [path] = (tmp_path / "logs").glob("*.eval")
    log = read_eval_log(str(path))
    assert log.eval.model == "csp/oracle" and log.eval.metadata["method_label"] == records[0].method_label
    assert [s.id for s in log.samples] == ["t1_00", "t2_00"]
    for sample, record in zip(log.samples, records, strict=True):
        assert sample.scores["csp_scorer"].value == {"strict": "C", "paper": "C"}
        assert sample.input.startswith("A robot moves on a grid")
        assert len(sample.messages) == 1 + record.lm_calls and sample.messages[1].text.startswith("[task] ")
    strict = {k: m.value for k, m in log.results.scores[0].metrics.items()}
    assert strict == {"accuracy": 1.0, "stderr": 0.0, "grouped_tier1_accuracy": 1.0, "grouped_tier1_stderr": 0.0,
                      "grouped_tier2_accuracy": 1.0, "grouped_tier2_stderr": 0.0}


def test_an_infrastructure_fault_is_an_error_not_a_score(tmp_path, monkeypatch):
    monkeypatch.setenv("CSP_TEST_LOG_KEY", "sk-loopback")
    run = tmp_path / "run"
    with FakeOpenAIServer(queue=[Reply(status=503, content="upstream unavailable", error_type="overloaded_error", headers={"retry-after": "0"})] * 4) as server:
        settings = compose_settings("+task=gridworld", "model=local", f"model.api_base={server.base_url}",
                                    "model.api_key_env=CSP_TEST_LOG_KEY", "model.num_retries=0", "model.cache=false", "method.max_rounds=1",
                                    "ids=[t1_00]", "runner.progress=false")
        [record] = Evaluation(settings, run, echo=lambda _: None).run()
    assert not record.evaluated
    assert main(["log", str(run), "--log-dir", str(tmp_path / "logs")]) == 0
    [sample] = read_eval_log(str(next((tmp_path / "logs").glob("*.eval")))).samples
    assert not sample.scores and sample.error is not None and "infrastructure fault" in sample.error.message


def test_a_folder_without_results_is_one_line(tmp_path, capsys):
    assert main(["log", str(tmp_path)]) == 2
    assert capsys.readouterr().err.strip().startswith(f"error: {tmp_path}: no results in")
