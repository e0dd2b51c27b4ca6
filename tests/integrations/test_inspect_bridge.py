"""csp inside inspect_ai, offline: the task found through the entry point, csp's oracle as `csp/oracle`, csp's
validators scoring csp's methods and inspect's own generate(), inspect's mock model, logs as inspect view reads them."""

from __future__ import annotations

from importlib.metadata import entry_points
from pathlib import Path

import pytest

inspect_ai = pytest.importorskip("inspect_ai", reason="the inspect_ai bridge needs the csp[inspect] extra")


def _import_as_installed() -> None:
    """Import the bridge with the source folder off sys.path, as it is for `inspect eval` itself; then put it back.

    `python -m pytest` puts the source folder first on sys.path, where setuptools leaves a csp.egg-info that
    lacks the editable install's record; inspect names an installed package's tasks by the package (csp/...)
    when they are registered, at import, only if it reads that record."""
    import importlib
    import sys

    source = Path(__file__).resolve().parents[2]
    saved = list(sys.path)
    sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != source]
    try:
        importlib.import_module("csp.integrations.inspect_ai.registry")
    finally:
        sys.path[:] = saved


_import_as_installed()

from inspect_ai import eval as inspect_eval  # noqa: E402
from inspect_ai.log import read_eval_log  # noqa: E402
from inspect_ai.model import ModelOutput, get_model  # noqa: E402

from csp.integrations.inspect_ai.scorer import RESULT_KEY  # noqa: E402
from csp.integrations.inspect_ai.task import benchmark  # noqa: E402
from csp.tasks.store import load_instances  # noqa: E402

IDS = "t1_00,t2_00"


def _run(task, model, tmp_path, **kwargs):
    [log] = inspect_eval(task, model=model, log_dir=str(tmp_path), display="none", **kwargs)
    assert log.status == "success", log.error
    return read_eval_log(log.location)  # as `inspect view` reads it back


def _metrics(log, name):
    [score] = [s for s in log.results.scores if s.name == name]
    return {key: metric.value for key, metric in score.metrics.items()}


@pytest.fixture(scope="module")
def oracle_log(tmp_path_factory):
    """The CSP loop on two instances through the entry point's task name, answered by the oracle."""
    return _run("csp/benchmark", "csp/oracle", tmp_path_factory.mktemp("logs"),
                task_args={"task": "gridworld", "ids": IDS, "max_rounds": 2})


def test_the_entry_point_names_the_bridge():
    assert any(ep.value == "csp.integrations.inspect_ai.registry" for ep in entry_points(group="inspect_ai"))


def test_the_csp_loop_runs_offline_and_is_scored_strict_and_paper(oracle_log):
    samples = oracle_log.samples
    assert [s.id for s in samples] == IDS.split(",")
    for sample in samples:
        assert sample.scores["csp_scorer"].value == {"strict": "C", "paper": "C"}
        meta = sample.scores["csp_scorer"].metadata
        assert meta["strict_code"] == "ok" and meta["ratio"] == 1.0
        assert sample.metadata["tier"] in (1, 2) and sample.metadata["task"] == "gridworld"
        assert sample.store[RESULT_KEY]["trace"], "the method's rounds are kept for inspect view"
        assert "reference" not in sample.metadata
    strict = _metrics(oracle_log, "strict")
    assert strict["accuracy"] == 1.0 and strict["grouped_tier1_accuracy"] == strict["grouped_tier2_accuracy"] == 1.0
    assert strict["csp/cost_ratio"] == 1.0 and _metrics(oracle_log, "paper")["accuracy"] == 1.0
    # Every call went to csp's oracle, by role; the labels say what produced the scores.
    assert oracle_log.eval.model == "csp/oracle"
    assert {"task", "check", "steer"} <= set(oracle_log.stats.role_usage)
    meta = oracle_log.eval.metadata
    assert meta["method_label"] == "csp[max_rounds=2]" and meta["benchmark_version"] is not None
    assert meta["isolation"]


def test_inspects_generate_is_judged_by_csps_validators(tmp_path):
    # A bare question, answered by the oracle as a model answering directly would.
    log = _run(benchmark(task="blocksworld", ids="t1_00", method="generate"), "csp/oracle", tmp_path)
    [sample] = log.samples
    assert sample.scores["csp_scorer"].value["strict"] == "C" and log.eval.metadata["method_label"] == "generate"


def test_a_mock_models_reply_fails_by_the_rule_it_breaks(tmp_path):
    [instance] = [i for i in load_instances("gridworld") if i.id == "t1_00"]
    good = f"<<<{instance.reference.answer}>>>"
    mock = get_model("mockllm/model", custom_outputs=[ModelOutput.from_content("mockllm/model", "no plan here"),
                                                      ModelOutput.from_content("mockllm/model", good)])
    log = _run(benchmark(task="gridworld", ids="t1_00,t1_01", method="generate"), mock, tmp_path, max_samples=1)
    first, second = log.samples
    assert first.scores["csp_scorer"].value["strict"] == "I"
    assert first.scores["csp_scorer"].metadata["strict_code"] not in ("ok", None)
    assert first.scores["csp_scorer"].explanation.startswith("strict ")
    # The second reply is t1_00's reference: right for t1_00 only, so wrong here and judged on its merits.
    assert second.id == "t1_01" and second.scores["csp_scorer"].value["strict"] == "I"


def test_a_mock_model_under_the_csp_loop_is_an_error_not_a_score(tmp_path):
    # Replies that are not the role's fields: DSPy cannot read them, and inspect records the sample as failed.
    [log] = inspect_eval(benchmark(task="gridworld", ids="t1_00", max_rounds=2), model="mockllm/model",
                         log_dir=str(tmp_path), display="none")
    [sample] = read_eval_log(log.location).samples
    assert sample.error is not None and not sample.scores


def test_closed_loop_and_unknown_methods_are_refused_in_one_line():
    with pytest.raises(ValueError, match="does not run as an inspect solver"):
        benchmark(task="gridworld", method="saycan")


def test_the_oracle_is_the_only_model_of_the_provider():
    with pytest.raises(ValueError, match="one model, csp/oracle"):
        get_model("csp/gpt", memoize=False)


def test_every_baseline_solver_runs_on_inspects_model(tmp_path):
    from csp.integrations.inspect_ai.solver import OPEN_LOOP_KINDS

    kinds = [k for k in OPEN_LOOP_KINDS if k != "csp"]
    logs = inspect_eval([benchmark(task="gridworld", ids="t1_00", method=k) for k in kinds], model="csp/oracle",
                        log_dir=str(tmp_path), display="none")
    assert sorted(log.eval.metadata["method_label"] for log in logs) == sorted(kinds)
    for log in logs:
        [sample] = log.samples
        assert log.status == "success" and sample.scores["csp_scorer"].value == {"strict": "C", "paper": "C"}
