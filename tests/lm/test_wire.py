"""Every shipped model config on the wire: the real dspy.LM and LiteLLM path over HTTP to a loopback
server speaking the config's protocol (Anthropic Messages, OpenAI chat, Mistral chat)."""

import json

import pytest
from wire_support import WIRES, settings_for, wire_overrides

from csp.lm.check import check_run_models
from csp.run.evaluation import Evaluation
from csp.testing.fake_anthropic import invalid_request, overloaded, rate_limited
from csp.testing.fake_openai import Reply, oracle_responder

PROMPT, COMPLETION = 120, 40
SECRET = "sk-wire-test-5e4d3c2b1a-never-on-disk"


def solve(wire, server, out, *extra):
    """Preflight, then one instance end to end; returns the preflight's warnings and the record."""
    settings = settings_for(*wire_overrides(wire, server.base_url, *extra))
    warnings = check_run_models(settings)
    [record] = Evaluation(settings, out, echo=lambda _: None).run()
    return warnings, record


def responder(wire):
    return oracle_responder("gridworld", prompt_tokens=PROMPT, completion_tokens=COMPLETION,
                            cache_read_tokens=wire.cache_read, cache_write_tokens=wire.cache_write)


@pytest.mark.parametrize("config", sorted(WIRES))
def test_each_config_solves_an_instance_with_tokens_and_cost(tmp_path, monkeypatch, config):
    wire = WIRES[config]
    monkeypatch.setenv(wire.key_env, SECRET)
    with wire.server(responder(wire), served_model=wire.served_model) as server:
        warnings, record = solve(wire, server, tmp_path)
    calls = len(server.requests)
    assert record.success_strict and record.error is None and calls == record.lm_calls >= 2
    assert record.tokens_in == calls * wire.reported_prompt_tokens(PROMPT)
    assert record.tokens_out == calls * COMPLETION
    assert record.cost_usd == pytest.approx(calls * wire.call_cost(PROMPT, COMPLETION), rel=1e-9)
    # Only the unpriced local server is announced, and it says so rather than costing silently nothing.
    if wire.price_in:
        assert warnings == []
    else:
        assert len(warnings) == 1 and "has no price" in warnings[0] and "model.input_cost_per_token" in warnings[0]
    # What was sent is what the record says was sent, and the served version is the server's.
    sent = {r["model"] for r in server.requests}
    for role, settings in record.call_settings.items():
        assert {settings.sent_model} == sent, role
        assert settings.served_models == [wire.served_model or settings.sent_model]
        assert settings.temperature == server.requests[0]["temperature"] == (1.0 if config == "claude" else 0.0)
        assert settings.max_tokens == server.requests[0]["max_tokens"] == 4096
    assert set(server.paths) == {"/v1/messages" if wire.anthropic else "/v1/chat/completions"}
    # The key went to the server and nowhere on disk.
    assert all(h.get(wire.key_header, h.get(wire.key_header.title(), "")).endswith(SECRET)
               for h in ({k.lower(): v for k, v in h.items()} for h in server.headers_seen))
    for path in tmp_path.rglob("*"):
        if path.is_file():
            assert SECRET not in path.read_text(errors="replace"), path
    print(f"{config}: solved={record.success_strict} calls={calls} tokens={record.tokens_in}/{record.tokens_out} "
          f"cost=${record.cost_usd:.6f}")


@pytest.mark.parametrize("config, faults", [
    ("claude", [rate_limited("0.01"), overloaded("0.01")]),
    ("gpt4o", [Reply(status=429, headers={"Retry-After": "0.01"}, error_type="rate_limit_error", content="slow")]),
    ("mistral_large", [Reply(status=429, headers={"Retry-After": "0.01"}, error_type="rate_limited",
                             content="Requests rate limit exceeded")]),
])
def test_rate_limits_and_overload_are_retried(tmp_path, monkeypatch, config, faults):
    wire = WIRES[config]
    monkeypatch.setenv(wire.key_env, SECRET)
    with wire.server(responder(wire), queue=list(faults)) as server:
        _, record = solve(wire, server, tmp_path, "method.max_rounds=1")
    assert record.success_strict and record.error is None
    assert len(server.requests) == record.lm_calls + len(faults)  # each fault was followed by a retry


@pytest.mark.parametrize("config", ["claude", "gpt4o", "mistral_large"])
def test_invalid_request_is_recorded_with_its_message_and_not_retried(tmp_path, monkeypatch, config):
    wire = WIRES[config]
    monkeypatch.setenv(wire.key_env, SECRET)
    message = "max_tokens: 999999 > 8192, which is the maximum allowed number of output tokens"
    bad = invalid_request(message) if wire.anthropic else Reply(status=400, error_type="invalid_request_error",
                                                                content=message)
    with wire.server(responder(wire), queue=[bad]) as server:
        _, record = solve(wire, server, tmp_path)
    assert len(server.requests) == 1  # a request the provider rejects is not sent again
    # A rejected request says nothing of the model: an infrastructure fault, not a result.
    assert not record.success_strict and record.strict.code == "invalid_request" and not record.evaluated
    assert record.fault.kind == "infrastructure" and record.fault.role == "task"
    assert message in record.error and wire.server(responder(wire)).base_url.split(":")[0] in record.error
    transcript = json.loads((tmp_path / "transcripts" / "t1_00.json").read_text())
    assert message in transcript["error"]
