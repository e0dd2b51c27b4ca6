"""Concurrency, the rate limit, Retry-After and the budget cap, over HTTP to the loopback server.

Costs are real LiteLLM prices: `openai/gpt-4o` from the local cost map ($2.50 per million
input tokens), so 100 000 scripted prompt tokens cost $0.25 a call.
"""

import time

import pytest
from runner_support import local_model, settings_for

from csp import sandbox
from csp.run.evaluation import Evaluation
from csp.testing.fake_openai import FakeOpenAIServer, Reply, oracle_responder

IDS = "ids=[t1_00,t1_01,t1_02,t1_03,t1_04,t1_05]"


class TimedServer(FakeOpenAIServer):
    """The loopback server, also noting when each request arrived."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.arrivals: list[float] = []

    def next_reply(self, body):
        self.arrivals.append(time.monotonic())
        return super().next_reply(body)


def evaluation(server, out, *extra, echo=None):
    settings = settings_for("+task=gridworld", "method.max_rounds=1", *local_model(server.base_url), *extra)
    return Evaluation(settings, out, echo=echo or (lambda _: None))


def test_instances_run_concurrently_up_to_the_limit(tmp_path):
    with TimedServer(oracle_responder("gridworld", delay_s=0.5)) as server:
        records = evaluation(server, tmp_path, IDS, "runner.concurrency=4").run()
    assert len(records) == 6 and all(r.success_strict for r in records)
    assert server.max_in_flight == 4


def test_rate_limit_spaces_requests_across_threads(tmp_path):
    with TimedServer(oracle_responder("gridworld")) as server:
        records = evaluation(server, tmp_path, IDS, "runner.concurrency=6", "runner.max_rpm=300").run()
    assert len(records) == 6
    # 300 per minute is one start per 0.2 s; arrivals jitter a little with the client's own latency.
    arrivals = server.arrivals
    gaps = [b - a for a, b in zip(arrivals, arrivals[1:], strict=False)]
    assert len(arrivals) == 6 and arrivals[-1] - arrivals[0] >= 5 * 0.2 - 0.05 and min(gaps) >= 0.1, gaps


def test_retry_after_is_honoured(tmp_path):
    queue = [Reply(status=429, headers={"Retry-After": "1.5"}, content="slow down")]
    with TimedServer(oracle_responder("gridworld"), queue=queue) as server:
        [record] = evaluation(server, tmp_path, "ids=[t1_00]").run()
    assert record.success_strict and record.error is None
    assert len(server.arrivals) == 2 and server.arrivals[1] - server.arrivals[0] >= 1.45


@pytest.mark.parametrize("concurrency", [1, 3])
def test_budget_stops_new_instances_once_spent(tmp_path, concurrency):
    messages = []
    with TimedServer(oracle_responder("gridworld", prompt_tokens=100_000, completion_tokens=0)) as server:
        run = evaluation(server, tmp_path, IDS, "runner.max_cost_usd=0.5", f"runner.concurrency={concurrency}",
                         echo=messages.append)
        records = run.run()
    assert all(r.cost_usd == pytest.approx(0.25) for r in records)
    if concurrency == 1:
        assert len(records) == 2 and len(server.requests) == 2
    else:  # instances already started finish; none starts after the cap
        assert 2 <= len(records) <= 3
    assert run.budget.spent == pytest.approx(0.25 * len(records))
    assert any("budget of $0.50 reached" in m and f"{6 - len(records)} instances not started" in m
               for m in messages)
    # A resumed run starts from what was spent, so the cap still holds.
    with TimedServer(oracle_responder("gridworld", prompt_tokens=100_000, completion_tokens=0)) as server:
        again = evaluation(server, tmp_path, IDS, "runner.max_cost_usd=0.5").run()
    assert len(again) == len(records) and not server.requests


def test_a_runs_sandbox_bound_is_its_own_and_leaves_the_process_bound_alone(tmp_path, monkeypatch):
    process_bound = sandbox.concurrency()
    bound = process_bound + 3
    run = Evaluation(settings_for("+task=gridworld", "model=oracle", "ids=[t1_00,t1_01]", "runner.progress=false",
                                  f"runner.sandbox_concurrency={bound}"), tmp_path, echo=lambda _: None)
    seen: list[int] = []
    run_program = sandbox.run

    def noting_the_bound(*args, **kwargs):
        seen.append(sandbox.current_pool().capacity)  # the pool this program takes its slot from
        return run_program(*args, **kwargs)

    monkeypatch.setattr(sandbox, "run", noting_the_bound)
    records = run.run()
    assert len(records) == 2 and all(r.success_strict for r in records)
    assert seen and set(seen) == {bound}
    assert sandbox.concurrency() == process_bound and sandbox.current_pool().capacity == process_bound
