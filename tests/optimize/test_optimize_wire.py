"""Bootstrap, MIPRO and GEPA on the wire: the shipped model configs against the loopback servers of both
protocols (OpenAI chat, Anthropic Messages), through DSPy and LiteLLM over HTTP as a user's key would go.

Every call is priced at tokens x the providers' prices, the money cap holds to the call, an outage mid-run
stops in one line and the same folder resumes, and a rejected key stops at once."""

import json

import pytest
from optimize_support import COMPLETION, PROMPT, PROPOSAL, Model, overrides, report, run
from wire_support import WIRES

from csp.testing.fake_openai import Reply

SECRET = "sk-optimize-wire-test-never-on-disk"
# One protocol each, both covered. For MIPRO and GEPA, TaskLLM answers wrongly until its instruction is the
# proposal, so they have something to find (and pay their proposer for it) instead of a perfect seed.
CASES = [("bootstrap", "gpt4o"), ("mipro", "claude"), ("gepa", "gpt4o")]
PHASES = {"bootstrap": {"dev_before", "bootstrapping", "dev_after"},
          "mipro": {"dev_before", "bootstrapping", "proposing", "evaluating"},
          "gepa": {"dev_before", "reflecting", "evaluating"}}


def model_for(optimizer: str, wire) -> Model:
    return Model(hard={"train_t1_00", "dev_t1_00"} if optimizer != "bootstrap" else set(), cache_read=wire.cache_read,
                 cache_write=wire.cache_write)


@pytest.mark.parametrize("optimizer, config", CASES)
def test_every_call_is_priced_per_role_and_phase(tmp_path, monkeypatch, optimizer, config):
    wire = WIRES[config]
    monkeypatch.setenv(wire.key_env, SECRET)
    model = model_for(optimizer, wire)
    echoed: list[tuple[int, str]] = []
    with wire.server(model) as server:
        outcome = run(tmp_path / "out", *overrides(optimizer, config, server.base_url),
                      echo=lambda line: echoed.append((len(server.requests), line)))
    assert outcome.status == "finished" and outcome.exit_code == 0, outcome.line
    data = report(tmp_path / "out")
    total = data["usage"]["total"]
    served = model.answered
    assert served == len(server.requests) and served > 0
    # Real calls are the requests the server answered; each at its tokens x the provider's prices.
    assert total["calls"] == served
    assert total["tokens_in"] == served * wire.reported_prompt_tokens(PROMPT)
    assert total["tokens_out"] == served * COMPLETION
    assert total["cost_usd"] == pytest.approx(served * wire.call_cost(PROMPT, COMPLETION), rel=1e-9)
    # Calls DSPy's cache answered are free and apart, with the price they had when first made.
    assert total["cached_cost_usd"] == pytest.approx(total["cached_calls"] * wire.call_cost(PROMPT, COMPLETION),
                                                     rel=1e-9)
    cells = data["usage"]["cells"]
    assert sum(c["usage"]["calls"] for c in cells) == served
    assert {c["phase"] for c in cells if c["usage"]["calls"]} >= PHASES[optimizer]
    proposer = data["usage"]["by_role"].get("proposer", {"calls": 0})["calls"]
    assert proposer == model.proposals and (proposer > 0) == (optimizer != "bootstrap")
    if optimizer != "bootstrap":  # it found the proposal: dev from 0 to 1, and the kept program carries it
        assert (data["dev_before"], data["dev_after"]) == (0.0, 1.0)
        assert PROPOSAL in (tmp_path / "out" / "program.json").read_text()
    text = (tmp_path / "out" / "optimize.md").read_text()
    assert "| role | phase | calls |" in text and f"${total['cost_usd']:.6f}" in text
    # The estimate came first, in one line, before any call (the preflight's warnings aside).
    sent, first = next((sent, line) for sent, line in echoed if line.startswith("estimate:"))
    assert sent == 0 and "\n" not in first and " calls" in first and "$" in first
    assert data["estimate"]["calls"] > 0
    for path in (tmp_path / "out").rglob("*"):
        if path.is_file() and path.suffix in {".json", ".md", ".txt"}:
            assert SECRET not in path.read_text(errors="replace"), path


# `after`: the calls served before the outage, so it falls inside compilation (3 on dev first with all roles,
# 1 with GEPA's one-round method); `more`: the calls the cap then allows.
@pytest.mark.parametrize("optimizer, config, after, more", [("bootstrap", "claude", 5, 2), ("mipro", "gpt4o", 8, 3),
                                                            ("gepa", "claude", 2, 1)])
def test_an_outage_stops_in_one_line_then_the_cap_holds_then_the_folder_finishes(tmp_path, monkeypatch, optimizer,
                                                                                  config, after, more):
    wire = WIRES[config]
    monkeypatch.setenv(wire.key_env, SECRET)
    price = wire.call_cost(PROMPT, COMPLETION)
    model = model_for(optimizer, wire)
    model.down, model.down_after = Reply(status=503, error_type="server_error", content="upstream down"), after
    out = tmp_path / "out"
    with wire.server(model) as server:
        args = overrides(optimizer, config, server.base_url)
        stopped = run(out, *args)
        assert model.failed == 1  # the failed call ended it: nothing was sent after it
        # A 5xx after the retries is the provider's fault, never a wrong answer scored 0.
        assert stopped.status == "stopped" and stopped.exit_code == 3 and stopped.stop.fault.reason == "server_error"
        assert "\n" not in stopped.line and server.base_url in stopped.line and f"hydra.run.dir={out}" in stopped.line
        assert [a["status"] for a in report(out)["attempts"]] == ["stopped"]

        # The provider is back; the cap counts the first attempt's spend and allows `more` calls.
        model.down = None
        cap = (after + more - 0.5) * price
        capped = run(out, *args, f"optimize.max_cost_usd={cap}")
        assert model.answered == after + more and len(server.requests) == after + more + 1
        assert capped.status == "stopped" and capped.stop.reason == "budget" and capped.exit_code == 0
        assert report(out)["usage"]["total"]["cost_usd"] == pytest.approx((after + more) * price, rel=1e-9)
        saved = json.loads((out / "program.json").read_text())  # the best program found so far
        assert saved["stopped"]["reason"] == "budget" and saved["provenance"]["optimizer"] == optimizer
        assert "**Stopped:** the budget of" in (out / "optimize.md").read_text()
        before = len(server.requests)
        again = run(out, *args, f"optimize.max_cost_usd={cap}")  # the same cap starts nothing
        assert len(server.requests) == before and again.stop.reason == "budget"

        finished = run(out, *args)  # no cap: it finishes
    assert finished.status == "finished" and finished.exit_code == 0
    data = report(out)
    assert [a["status"] for a in data["attempts"]] == ["stopped", "stopped", "finished"]
    assert data["usage"]["total"]["calls"] == model.answered  # every attempt, each served call once
    assert data["usage"]["total"]["cost_usd"] == pytest.approx(model.answered * price, rel=1e-9)
    later = [c for a in data["attempts"][1:] for c in a["usage"]["cells"]]
    assert not [c for c in later if c["phase"] == "dev_before"]  # measured before the stop, kept
    if optimizer == "gepa":
        assert (out / "gepa" / "gepa_state.bin").exists()  # GEPA resumed from its own checkpoint
    else:  # redone from the start: what earlier attempts had asked came from DSPy's cache, free
        assert sum(c["usage"]["cached_calls"] for c in later) >= after - 3


@pytest.mark.parametrize("optimizer, config", [("bootstrap", "claude"), ("mipro", "gpt4o"), ("gepa", "claude")])
def test_a_rejected_key_stops_at_once(tmp_path, monkeypatch, optimizer, config):
    wire = WIRES[config]
    monkeypatch.setenv(wire.key_env, SECRET)
    model = model_for(optimizer, wire)
    kind = "authentication_error" if wire.anthropic else "invalid_api_key"
    model.down, model.down_after = Reply(status=401, error_type=kind, content="invalid x-api-key"), 4
    with wire.server(model) as server:
        outcome = run(tmp_path / "out", *overrides(optimizer, config, server.base_url))
    assert len(server.requests) == 5 and model.failed == 1  # the 401 was the last request
    assert outcome.exit_code == 2 and outcome.stop.fatal and outcome.stop.fault.reason == "auth"
    assert "rejected the API key (401)" in outcome.line and wire.key_env in outcome.line


def test_with_calls_in_parallel_only_those_in_flight_finish_past_the_cap(tmp_path, monkeypatch):
    wire = WIRES["gpt4o"]
    monkeypatch.setenv(wire.key_env, SECRET)
    price = wire.call_cost(PROMPT, COMPLETION)
    model = Model()
    slow = model.prompts["dev_t2_00"]
    respond = model.oracle

    def staggered(body):
        # dev_t2_00's first call is still in flight when dev_t1_00's has ended, reached the cap, and its
        # thread's next call (CheckLLM's) was refused.
        reply = respond(body)
        reply.delay_s = 1.0 if any(slow in str(m.get("content")) for m in body["messages"]) else 0.1
        return reply

    model.oracle = staggered
    with wire.server(model) as server:
        outcome = run(tmp_path / "out", *overrides("gepa", "gpt4o", server.base_url, "tiers=[1,2]",
                                                   "method.max_rounds=3", "runner.concurrency=2",
                                                   f"optimize.max_cost_usd={0.5 * price}"))
    assert outcome.stop.reason == "budget" and server.max_in_flight == 2
    assert len(server.requests) == model.answered == 2  # the one that reached the cap, and the one in flight
    # The one in flight ended after the stop, and was waited for and counted before the report.
    assert report(tmp_path / "out")["usage"]["total"]["calls"] == 2
