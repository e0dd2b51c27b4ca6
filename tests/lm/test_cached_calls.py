"""Replies DSPy's cache serves are free and say so: $0, marked in the transcript, counted apart."""

import json

import pytest
from wire_support import settings_for

from csp.report.aggregate import Stats
from csp.run.evaluation import Evaluation
from csp.run.summary import summary_markdown
from csp.testing.fake_openai import FakeOpenAIServer, oracle_responder

IDS = "ids=[t1_00]"


def run(server, out, *extra):
    # A model name of its own keeps this test's cache entries apart from any other test's; its prices
    # are set in the config, as for a model LiteLLM's map does not list.
    settings = settings_for("+task=gridworld", "model=local", f"model.api_base={server.base_url}",
                            "model.name=openai/cache-test-model", "model.input_cost_per_token=2.5e-6",
                            "model.output_cost_per_token=1e-5", "model.cache=true", IDS,
                            "runner.concurrency=1", "runner.progress=false", *extra)
    evaluation = Evaluation(settings, out, echo=lambda _: None)
    return evaluation, sorted(evaluation.run(), key=lambda r: r.instance_id)


def test_a_rerun_served_from_the_cache_costs_nothing_and_is_counted_apart(tmp_path):
    with FakeOpenAIServer(oracle_responder("gridworld", prompt_tokens=1000, completion_tokens=100)) as server:
        _, first = run(server, tmp_path / "first")
        sent = len(server.requests)
        spent = sum(r.cost_usd for r in first)
        # The cap is below what the first run spent: only real spend counts, so nothing stops this run.
        again, second = run(server, tmp_path / "second", f"runner.max_cost_usd={spent / 4}")
    assert all(r.success_strict and r.lm_calls > 0 and r.cached_calls == 0 for r in first)
    assert spent == pytest.approx(sent * (1000 * 2.5e-6 + 100 * 1e-5))
    assert len(server.requests) == sent and len(second) == 1  # no request reached the server
    assert again.budget.spent == 0.0
    for old, new in zip(first, second, strict=True):
        assert new.success_strict and new.lm_calls == 0 and new.cost_usd == 0.0
        assert (new.tokens_in, new.tokens_out) == (0, 0)
        assert new.cached_calls == old.lm_calls
        assert (new.cached_tokens_in, new.cached_tokens_out) == (old.tokens_in, old.tokens_out)
        assert new.cached_cost_usd == pytest.approx(old.cost_usd)
        calls = json.loads((tmp_path / "second" / "transcripts" / f"{new.instance_id}.json").read_text())["calls"]
        assert calls and all(c["cached"] and c["cost"] == 0.0 and c["cached_usage"]["prompt_tokens"] == 1000
                             for c in calls)
    text = summary_markdown(second, title="cached", oracle=False)
    assert "cost: $0.0000" in text
    assert f"Cached calls (answered by DSPy's cache, $0 spent): {sent}; tokens in/out: {1000 * sent}/{100 * sent}" in text
    stats = Stats.of(second)  # what the report's tables and CSV show
    assert (stats.lm_calls, stats.cost_usd, stats.cached_calls) == (0, 0.0, sent)
    assert stats.cached_cost_usd == pytest.approx(spent)
    first_calls = json.loads((tmp_path / "first" / "transcripts" / "t1_00.json").read_text())["calls"]
    assert first_calls and not any(c["cached"] for c in first_calls)
