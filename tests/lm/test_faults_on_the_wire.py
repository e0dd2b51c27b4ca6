"""Hosted models on a bad day, on the wire (OpenAI chat and Anthropic Messages over loopback HTTP): every
fault is recorded as what it is, never scored as the model's answer, and nothing done is lost."""

import json
import os
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from wire_support import WIRES, settings_for

from csp.lm import ModelConfig, build_lm, model_max_output_tokens
from csp.run.evaluation import Evaluation
from csp.run.results import ResultsFile
from csp.run.summary import summary_markdown
from csp.testing.fake_openai import FakeOpenAIServer, Reply, oracle_responder

ROOT = Path(__file__).resolve().parents[2]
KEY = "sk-fault-test-key"
PROTOCOLS = ["gpt4o", "claude"]
PROMPT, COMPLETION = 120, 40


def role_of(body):
    """Which CSP role a request is from, by the output fields its system prompt asks for."""
    system = json.dumps(body.get("system", "")) + json.dumps(body.get("messages", [])[:1])
    if "check_program" in system:
        return "check"
    if "decision" in system:
        return "steer"
    return "task"


def scripted(wire, faults):
    """The oracle's replies, except the role's requests that `faults[role]` answers (a Reply or a function)."""
    oracle = oracle_responder("gridworld", prompt_tokens=PROMPT, completion_tokens=COMPLETION,
                              cache_read_tokens=wire.cache_read, cache_write_tokens=wire.cache_write)

    def respond(body):
        fault = faults.get(role_of(body))
        if fault is None:
            return oracle(body)
        return fault(body, oracle) if callable(fault) else fault

    return respond


def reply(wire, content, **kw):
    """A reply with the usage figures every scripted reply of this file reports."""
    return Reply(content=content, prompt_tokens=PROMPT, completion_tokens=COMPLETION, cache_read_tokens=wire.cache_read,
                 cache_write_tokens=wire.cache_write, **kw)


def overrides(wire, server, *extra, ids="[t1_00]"):
    return ["+task=gridworld", f"model={wire.config}", f"model.api_base={server.base_url}", f"ids={ids}",
            "runner.progress=false", "model.cache=false", *extra]


def run(wire, server, out, *extra, ids="[t1_00]", echo=None):
    evaluation = Evaluation(settings_for(*overrides(wire, server, *extra, ids=ids)), out,
                            echo=echo or (lambda _: None))
    return evaluation, evaluation.run()


def transcript(out, instance_id="t1_00"):
    return json.loads((out / "transcripts" / f"{instance_id}.json").read_text())


@pytest.fixture(autouse=True)
def keys(monkeypatch):
    for wire in WIRES.values():
        monkeypatch.setenv(wire.key_env, KEY)


@pytest.mark.parametrize("config", PROTOCOLS)
def test_a_truncated_reply_is_a_truncated_model_fault_not_a_wrong_plan(tmp_path, config):
    wire = WIRES[config]

    def cut(body, oracle):
        text = oracle(body).content
        return reply(wire, text[: len(text) // 2], finish_reason="length")

    with wire.server(scripted(wire, {"task": cut})) as server:
        _, [record] = run(wire, server, tmp_path)
    assert len(server.requests) == 1  # record: no second try, and no plan read from the cut text
    assert record.fault.kind == "model" and record.fault.reason == "truncated" and record.fault.role == "task"
    assert record.strict.code == "truncated" and not record.success_strict and record.evaluated
    assert "4096" in record.error and "model.on_truncation=retry" in record.error
    assert record.cost_usd == pytest.approx(wire.call_cost(PROMPT, COMPLETION))  # the cut reply was paid for
    saved = transcript(tmp_path)
    assert [c["finish_reason"] for c in saved["calls"]] == ["length"]
    assert saved["trace"][-1]["kind"] == "fault" and saved["trace"][-1]["data"]["reason"] == "truncated"
    assert ResultsFile(tmp_path / "results.jsonl").finished_ids() == {"t1_00"}  # a model fault is a result


@pytest.mark.parametrize("config", PROTOCOLS)
def test_on_truncation_retry_asks_again_with_the_limit_doubled(tmp_path, config):
    wire = WIRES[config]
    cuts = []

    def cut_once(body, oracle):
        answer = oracle(body)
        if not cuts:
            cuts.append(body["max_tokens"])
            return reply(wire, answer.content[:40], finish_reason="length")
        return answer

    with wire.server(scripted(wire, {"task": cut_once})) as server:
        _, [record] = run(wire, server, tmp_path, "model.on_truncation=retry", "method.max_rounds=1")
    ceiling = model_max_output_tokens(settings_for(*overrides(wire, server)).model)
    assert cuts == [4096] and server.requests[1]["max_tokens"] == min(8192, ceiling or 8192)
    assert record.success_strict and record.fault is None and record.lm_calls == 2
    assert record.call_settings["task"].on_truncation == "retry"
    assert [c["finish_reason"] for c in transcript(tmp_path)["calls"]] == ["length", "stop"]


@pytest.mark.parametrize("config", PROTOCOLS)
def test_a_fault_in_a_later_call_keeps_the_rounds_done_and_resume_finishes_it(tmp_path, config):
    wire = WIRES[config]
    failing = Reply(status=503, content="upstream unavailable", error_type="overloaded_error",
                    headers={"retry-after": "0"})
    with wire.server(scripted(wire, {"steer": failing})) as server:
        _, [record] = run(wire, server, tmp_path, "model.num_retries=1")
    assert record.fault.kind == "infrastructure" and record.fault.role == "steer" and not record.evaluated
    assert record.lm_calls == 2 and record.rounds == 1  # TaskLLM and CheckLLM were answered, and are kept
    assert record.cost_usd == pytest.approx(2 * wire.call_cost(PROMPT, COMPLETION))
    saved = transcript(tmp_path)
    kinds = [step["kind"] for step in saved["trace"]]
    assert kinds[0] == "task_llm" and "check_llm" in kinds and kinds[-1] == "fault"
    assert saved["trace"][0]["data"]["program"] and saved["answer"]
    assert [c["role"] for c in saved["calls"]] == ["task", "check"] and saved["error_trace"]
    assert ResultsFile(tmp_path / "results.jsonl").finished_ids() == set()
    # The provider is back: the same folder resumes the instance, and both attempts' spend is kept.
    messages = []
    with wire.server(scripted(wire, {})) as server:
        evaluation, [again] = run(wire, server, tmp_path, "model.num_retries=1", echo=messages.append)
    assert again.evaluated and again.success_strict
    assert any("0 instances already finished, 1 to go (1 of them again" in m for m in messages)
    assert evaluation.budget.spent == pytest.approx(record.cost_usd + again.cost_usd)


@pytest.mark.parametrize("config", PROTOCOLS)
def test_an_outage_mid_run_is_not_a_result_and_resume_runs_exactly_what_is_left(tmp_path, config):
    wire = WIRES[config]
    ids = "[t1_00,t1_01,t1_02,t1_03,t1_04,t1_05]"
    served = []

    def then_down(body, oracle):
        served.append(1)
        if len(served) == 2:  # the second answer is the last before the outage
            threading.Thread(target=server.stop).start()
        return oracle(body)

    server = wire.server(scripted(wire, {"task": then_down}))
    with server:
        evaluation, records = run(wire, server, tmp_path, "method.max_rounds=1", "model.num_retries=1",
                                  "runner.concurrency=1", ids=ids)
    port = server.port
    finished = [r for r in records if r.evaluated]
    assert len(finished) == 2 and all(r.success_strict for r in finished)
    faulted = [r for r in records if not r.evaluated]
    assert len(faulted) == 4 and {r.fault.reason for r in faulted} <= {"connection_refused", "connection"}
    assert all(f"127.0.0.1:{port}" in r.error for r in faulted)
    assert sum(evaluation.end.not_evaluated.values()) == 4
    assert (tmp_path / "results.jsonl").read_text().count('"instance_id"') == 6
    # The summary rates the two results only, and counts the four apart, by reason.
    summary = summary_markdown(records, title="t", oracle=False, end=evaluation.end)
    assert "| **all** | 2 | 2 (100.0%) | 2 (100.0%) |" in summary and "| 4 (connection" in summary
    assert "Not evaluated: 4 (connection" in summary
    # Back on the same address: resume evaluates the four and nothing already finished.
    messages = []
    with wire.server(scripted(wire, {}), port=port) as back:
        evaluation, records = run(wire, back, tmp_path, "method.max_rounds=1", "model.num_retries=1",
                                  "runner.concurrency=1", ids=ids, echo=messages.append)
    assert len(back.requests) == 4 and all(r.evaluated and r.success_strict for r in records)
    assert any("2 instances already finished, 4 to go" in m for m in messages)
    assert evaluation.end.not_evaluated == {}


@pytest.mark.parametrize("config", PROTOCOLS)
def test_a_reply_in_prose_is_unparseable_and_keeps_both_adapters_errors(tmp_path, config):
    wire = WIRES[config]
    prose = reply(wire, "The robot should simply walk to the goal, avoiding the walls.")
    with wire.server(scripted(wire, {"task": prose})) as server:
        _, [record] = run(wire, server, tmp_path)
    assert len(server.requests) == 2  # the chat adapter's call, then its JSON fallback's
    assert record.fault.kind == "model" and record.fault.reason == "unparseable" and record.evaluated
    assert record.fault.role == "task" and "task model's reply" in record.error
    assert "ChatAdapter" in record.error and "JSONAdapter" in record.error
    assert record.lm_calls == 2 and record.cost_usd == pytest.approx(2 * wire.call_cost(PROMPT, COMPLETION))


def cli(args, env_extra=None):
    env = {**os.environ, **(env_extra or {})}
    return subprocess.run([sys.executable, "-m", "csp", *args], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=300)


def test_a_rejected_key_halts_the_command_at_once_in_one_line_with_exit_2(tmp_path):
    wire = WIRES["gpt4o"]
    rejected = Reply(status=401, error_type="invalid_api_key", content="Incorrect API key provided")
    with wire.server(scripted(wire, {"task": rejected})) as server:
        proc = cli([*overrides(wire, server, "runner.concurrency=1", ids="[t1_00,t1_01,t1_02,t1_03]"),
                    f"hydra.run.dir={tmp_path}"], {wire.key_env: KEY})
    assert proc.returncode == 2, proc.stderr
    assert len(server.requests) == 1  # not retried, and no other instance started
    last = proc.stderr.strip().splitlines()[-1]
    assert last.startswith("error: run halted:") and "(401)" in last and "model config 'gpt4o'" in last
    assert server.base_url in last and f"${wire.key_env}" in last and "resume with: python -m csp" in last
    assert "Traceback" not in proc.stderr and KEY not in proc.stderr
    records = ResultsFile(tmp_path / "results.jsonl")
    assert [r.fault.reason for r in records.read()] == ["auth"] and records.finished_ids() == set()


@pytest.mark.parametrize("config", PROTOCOLS)
@pytest.mark.parametrize("concurrency", [1, 4])
def test_a_rejected_key_halts_the_run_and_records_no_result(tmp_path, config, concurrency):
    wire = WIRES[config]
    rejected = Reply(status=401, error_type="authentication_error", content="invalid x-api-key")
    with wire.server(scripted(wire, {"task": rejected})) as server:
        evaluation, records = run(wire, server, tmp_path, f"runner.concurrency={concurrency}",
                                  ids="[t1_00,t1_01,t1_02,t1_03,t1_04,t1_05,t1_06,t1_07]")
    # Only the instances already in flight when the first 401 came back were sent; none started after it.
    assert len(server.requests) == len(records) <= concurrency
    assert evaluation.end.halted_by.reason == "auth" and f"model config {config!r}" in evaluation.end.halted_by.message
    assert evaluation.end.not_started == 8 - len(records) and not any(r.evaluated for r in records)


@pytest.mark.parametrize("concurrency", [1, 8, 16])
def test_the_budget_holds_at_any_concurrency(tmp_path, concurrency):
    """Each instance costs 1 call of 500 + 3000 tokens at gpt-4o's prices; the cap is 5 instances' worth."""
    wire = WIRES["gpt4o"]
    per_call = 500 * wire.price_in + 3000 * wire.price_out
    cap = 5 * per_call
    ids = "[" + ",".join(f"t{tier}_{i:02d}" for tier in (1, 2) for i in range(10)) + "]"
    answer = oracle_responder("gridworld", prompt_tokens=500, completion_tokens=3000, delay_s=0.2)
    with wire.server(answer) as server:
        evaluation, records = run(wire, server, tmp_path, "method.max_rounds=1", f"runner.max_cost_usd={cap}",
                                  f"runner.concurrency={concurrency}", ids=ids)
    spent = evaluation.budget.spent
    assert spent == pytest.approx(len(server.requests) * per_call)
    # Never past the cap by more than one instance's cost (the first wave reserves an estimate each).
    assert cap <= spent <= cap + per_call + 1e-12, (concurrency, spent / per_call)
    assert evaluation.end.budget_reached and evaluation.end.not_started == 20 - len(records)
    summary = summary_markdown(records, title="t", oracle=False, end=evaluation.end)
    assert f"Budget: cap ${cap:.2f} reached; spent ${spent:.4f}" in summary
    print(f"concurrency {concurrency}: {len(records)} instances, spent ${spent:.4f} of ${cap:.4f} "
          f"({spent / cap:.2f}x)")


CLOSED_PORT = "http://127.0.0.1:9/v1"


def fault_of(config, api_base, **settings):
    """The fault one call of the shipped config meets at `api_base`."""
    from csp.faults import classify

    wire = WIRES[config]
    model = settings_for(f"model={wire.config}", "+task=gridworld").model
    lm = build_lm(ModelConfig.model_validate({**model.model_dump(), "api_base": api_base, "cache": False,
                                              "num_retries": 1, **settings}))
    lm.role = "task"
    with pytest.raises(Exception) as caught:
        lm("hello")
    return classify(caught.value)


@pytest.mark.parametrize("config", PROTOCOLS)
@pytest.mark.parametrize("status, error_type, reason, hint", [
    (401, "authentication_error", "auth", "check the key in $"),
    (403, "permission_error", "permission", "lacks permission"),
    (404, "not_found_error", "model_not_found", "check model.name"),
    (429, "rate_limit_error", "rate_limit", "after 1 retry (429)"),
    (500, "api_error", "server_error", "answered 500 after 1 retry"),
])
def test_http_faults_read_as_one_line_naming_the_address(config, status, error_type, reason, hint):
    wire = WIRES[config]
    reply = Reply(status=status, error_type=error_type, content="scripted", headers={"retry-after": "0"})
    with wire.server(queue=[reply, reply]) as server:
        fault = fault_of(config, server.base_url)
    assert fault.reason == reason and fault.kind == "infrastructure" and fault.status == status
    assert server.base_url in fault.message and hint in fault.message and "\n" not in fault.message
    assert fault.fatal == (reason in {"auth", "permission", "model_not_found"})


@pytest.mark.parametrize("config", PROTOCOLS)
def test_network_faults_read_as_one_line_naming_the_address(config):
    refused = fault_of(config, CLOSED_PORT)
    assert refused.reason == "connection_refused"
    assert "connection refused by http://127.0.0.1:9/v1 after 1 retry" in refused.message
    dns = fault_of(config, "http://no-such-host.invalid/v1", num_retries=0)
    assert dns.reason == "dns" and "no-such-host.invalid" in dns.message
    with FakeOpenAIServer(queue=[Reply(content="x")] * 4) as plain:
        tls = fault_of(config, plain.base_url.replace("http:", "https:"), num_retries=0)
    assert tls.reason == "tls" and "https://127.0.0.1" in tls.message
    with FakeOpenAIServer(queue=[Reply(content="late", delay_s=2)] * 2) as slow:
        timeout = fault_of(config, slow.base_url, timeout_s=0.3)
    assert timeout.reason == "timeout" and "within 0.3 s after 1 retry" in timeout.message
    assert all(not f.fatal and "\n" not in f.message for f in (refused, dns, tls, timeout))


@pytest.mark.parametrize("config, reply", [
    ("gpt4o", Reply(status=429, error_type="insufficient_quota", headers={"retry-after": "0"},
                    content="You exceeded your current quota, please check your plan and billing details.")),
    ("claude", Reply(status=400, error_type="invalid_request_error",
                     content="Your credit balance is too low to access the Anthropic API.")),
])
def test_an_exhausted_quota_is_fatal_and_names_the_key(config, reply):
    wire = WIRES[config]
    with wire.server(queue=[reply, reply]) as server:
        fault = fault_of(config, server.base_url)
    assert fault.reason == "quota" and fault.fatal and fault.kind == "infrastructure"
    assert server.base_url in fault.message and f"${wire.key_env}" in fault.message
