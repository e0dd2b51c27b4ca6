"""The bill before the run: prompts built and counted without a model call, against a scripted run's real tokens,
priced with and without prompt caching, one line per cell of a sweep and their total."""

from __future__ import annotations

import pytest

from csp.cli.run import main
from csp.lm import offline_litellm
from csp.lm.cache_replay import _text
from csp.run.bill import RoleBill, _cached_price, estimate_run
from csp.run.compose import compose_settings
from csp.run.evaluation import Evaluation
from csp.testing.fake_anthropic import FakeAnthropicServer
from csp.testing.fake_openai import oracle_responder
from csp.testing.multiround import always_continue

MODEL = "anthropic/claude-sonnet-5-5"
KEY = "CSP_TEST_ESTIMATE_KEY"


def counted(responder):
    """The responder, reporting the tokens of what was really sent and written (LiteLLM's counter)."""
    litellm = offline_litellm()

    def respond(body):
        reply = responder(body)
        sent = _text(body.get("system")) + "".join(_text(m.get("content")) for m in body["messages"])
        reply.prompt_tokens = int(litellm.token_counter(model=MODEL, text=sent))
        reply.completion_tokens = int(litellm.token_counter(model=MODEL, text=reply.content))
        return reply

    return respond


def _settings(server, *extra):
    return compose_settings("+task=boxnet", "model=claude", f"model.api_base={server.base_url}", f"model.api_key_env={KEY}",
                            "model.cache=false", "method.max_rounds=2", "ids=[t1_00,t7_00]", "runner.concurrency=1",
                            "runner.progress=false", *extra)


@pytest.fixture(scope="module")
def scripted(tmp_path_factory):
    """A scripted run (all rounds made) and the server, left up so the estimate could reach it."""
    import os

    os.environ.setdefault(KEY, "sk-loopback")
    out = tmp_path_factory.mktemp("run")
    with FakeAnthropicServer(counted(always_continue(oracle_responder("boxnet")))) as server:
        records = Evaluation(_settings(server), out, echo=lambda _: None).run()
        sent = len(server.requests)
        bill = estimate_run(_settings(server, f"runner.estimate_from={out}"), "boxnet")
        assert len(server.requests) == sent  # the estimate called no model
        yield records, bill


def test_the_estimate_is_within_15_percent_of_the_real_input_tokens(scripted):
    records, bill = scripted
    real_in = sum(r.tokens_in for r in records)
    assert bill.calls == sum(r.lm_calls for r in records)
    assert abs(bill.tokens_in - real_in) / real_in <= 0.15, (bill.tokens_in, real_in)
    assert "as in" in bill.assumptions and "2 rounds" in bill.assumptions


def test_prompt_caching_lowers_the_bill_of_long_prompts(scripted):
    _, bill = scripted
    # boxnet's tier-7 question with TaskLLM's instructions passes Anthropic's 1024-token minimum.
    task = next(r for r in bill.roles if r.role == "task")
    assert task.cached_tokens > 0 and task.written_tokens > 0
    assert bill.usd_cached is not None and bill.usd is not None and bill.usd_cached < bill.usd


def test_cache_reads_and_writes_are_priced_as_the_config_says():
    settings = compose_settings("+task=gridworld", "model=claude", "model.input_cost_per_token=1e-6",
                                "model.output_cost_per_token=1e-5", "model.cache_read_input_token_cost=1e-7",
                                "model.cache_creation_input_token_cost=2e-6")
    role = RoleBill(role="task", model=MODEL, tokens_in=10_000, tokens_out=1_000, cached_tokens=6_000,
                    written_tokens=2_000)
    expected = 2_000 * 1e-6 + 6_000 * 1e-7 + 2_000 * 2e-6 + 1_000 * 1e-5
    assert _cached_price(settings.model, role) == pytest.approx(expected, rel=1e-12)


def test_a_sweep_prints_each_cell_and_the_total(tmp_path, capsys):
    code = main(["-m", "+task=gridworld", "model=claude", "method=only_question,code_answer", "n=2",
                 "runner.estimate=true", f"hydra.sweep.dir={tmp_path}"])
    out = capsys.readouterr().out
    cells = [line for line in out.splitlines() if line.startswith("estimate: ")]
    [total] = [line for line in out.splitlines() if line.startswith("estimate total over 2 runs: ")]
    assert code == 0 and len(cells) == 2
    calls = [int(line.split(" instances, ")[1].split(" calls")[0]) for line in cells]
    assert calls == [2, 2] and "4 calls" in total
    assert not list(tmp_path.rglob("results.jsonl"))  # nothing was run


def test_an_estimate_from_a_folder_without_results_is_one_line(tmp_path, capsys):
    code = main(["+task=gridworld", "model=claude", f"runner.estimate_from={tmp_path}", f"hydra.run.dir={tmp_path}/run"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and err[-1].startswith("error: runner.estimate_from: no finished run in")


def test_the_stand_in_keeps_every_loop_going_with_values_of_each_fields_type():
    from csp.run.bill import stand_in_reply

    system = ("Your input fields are:\n1. `question` (str): q\nYour output fields are:\n"
              "1. `next_thought` (str): t\n2. `next_tool_name` (Literal['python', 'finish']): n\n"
              "3. `next_tool_args` (dict[str, Any]): a\n4. `ranking` (list[int]): r\nAll interactions will be")
    reply = stand_in_reply(system, 100)
    assert "[[ ## next_tool_name ## ]]\npython" in reply and "[[ ## next_tool_args ## ]]\n{}" in reply
    assert "[[ ## ranking ## ]]\n[0]" in reply and reply.count("plan") >= 90


def test_a_cell_without_an_estimate_is_said_and_left_out_of_the_total():
    from csp.run.bill import Bill, total_lines

    done = Bill(label="a", instances=1, rounds=1, assumptions="x", roles=[RoleBill(role="task", model=MODEL, calls=2,
                                                                                 tokens_in=10, tokens_out=5, usd=1.0,
                                                                                 usd_cached=0.5)])
    missing = Bill(label="b", instances=1, rounds=None, assumptions="", roles=[], unavailable="AdapterParseError: x")
    assert missing.lines() == ["estimate: b: not available: AdapterParseError: x"]
    assert total_lines([done, missing]) == ["estimate total over 1 runs (1 more without an estimate): 2 calls, 10 input "
                                            "and 5 output tokens, $1.00 without prompt caching, $0.50 with it"]
