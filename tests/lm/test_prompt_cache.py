"""Prompt caching on the wire: Anthropic breakpoints after each role's stable prefix, byte-identical across rounds
and instances; none when turned off; OpenAI requests stable-first without any marking."""

from __future__ import annotations

import json
from collections import defaultdict

import pytest
from wire_support import WIRES, settings_for, wire_overrides

from csp.lm.cache import stable_prefix_end, with_breakpoints
from csp.lm.cache_replay import _text, cache_share, replay
from csp.run.evaluation import Evaluation
from csp.run.results import RESULTS_FILE, ResultsFile
from csp.testing.fake_openai import oracle_responder
from csp.testing.multiround import always_continue

IDS = "ids=[t1_00,t2_00]"


def _run(config, out, *extra):
    """Two gridworld instances, two rounds each, against the config's loopback server; the bodies it got."""
    wire = WIRES[config]
    with wire.server(always_continue(oracle_responder("gridworld"))) as server:
        settings = settings_for(*wire_overrides(wire, server.base_url, "runner.concurrency=1", "method.max_rounds=2",
                                                *extra), IDS)
        records = Evaluation(settings, out, echo=lambda _: None).run()
    assert [r.rounds for r in records] == [2] * len(records)
    return server.requests


@pytest.fixture(scope="module")
def anthropic_bodies(tmp_path_factory):
    import os

    os.environ.setdefault(WIRES["claude"].key_env, "sk-loopback")
    return _run("claude", tmp_path_factory.mktemp("anthropic"))


def _marked(block):
    return "cache_control" in block


def _breakpoint_prefixes(body):
    """The wire content up to each breakpoint of one Anthropic request, serialised as sent."""
    pieces, out = [], []
    for block in body["system"]:
        pieces.append(block)
        if _marked(block):
            out.append(json.dumps(pieces, sort_keys=True))
    for message in body["messages"]:
        for block in message["content"]:
            pieces.append([message["role"], block])
            if _marked(block):
                out.append(json.dumps(pieces, sort_keys=True))
    return out


def test_anthropic_prefixes_are_byte_identical_across_rounds_and_instances(anthropic_bodies):
    by_role = defaultdict(list)
    for body in anthropic_bodies:
        by_role[body["system"][0]["text"]].append(body)
    assert len(by_role) == 3  # TaskLLM, CheckLLM and SteerLLM
    for bodies in by_role.values():
        prefixes = [_breakpoint_prefixes(b) for b in bodies]
        assert all(len(p) == 2 for p in prefixes)
        # After the instructions: one prefix for every call of the role, both instances included.
        assert len({p[0] for p in prefixes}) == 1
        # After the question: one prefix per instance, the same in every round.
        by_question = defaultdict(set)
        for body, p in zip(bodies, prefixes, strict=True):
            by_question[body["messages"][-1]["content"][0]["text"]].add(p[1])
        assert len(by_question) == 2 and all(len(v) == 1 for v in by_question.values())
        assert all(len(body["messages"][-1]["content"]) == 2 for body in bodies)  # the changing part after it


def test_breakpoints_split_text_without_changing_it(anthropic_bodies, tmp_path):
    plain = _run("claude", tmp_path, "model.prompt_cache=false")
    assert not any("cache_control" in json.dumps(b) for b in plain)
    assert all(isinstance(b["system"], str) or not any(map(_marked, b["system"])) for b in plain)

    def flat(body):
        return [_text(body["system"]), *(_text(m["content"]) for m in body["messages"])]

    assert [flat(b) for b in anthropic_bodies] == [flat(b) for b in plain]
    # The results say whether breakpoints were sent.
    [record, _] = ResultsFile(tmp_path / RESULTS_FILE).read()
    assert {s.prompt_cache for s in record.call_settings.values()} == {False}


def test_openai_requests_put_the_stable_part_first_unmarked(tmp_path, monkeypatch):
    monkeypatch.setenv(WIRES["gpt4o"].key_env, "sk-loopback")
    bodies = _run("gpt4o", tmp_path)
    assert not any("cache_control" in json.dumps(b) for b in bodies)
    calls = replay(bodies, "openai", lambda text: len(text), min_tokens=1)
    # Every call after a role's first on an instance finds its instructions and question already sent.
    for call, body in zip(calls, bodies, strict=True):
        system, user = body["messages"][0]["content"], body["messages"][-1]["content"]
        assert body["messages"][0]["role"] == "system" and stable_prefix_end(user) > 0
        if call.round >= 2:
            assert call.cached_tokens == len(system) + stable_prefix_end(user)
    share = cache_share(calls)
    assert share.later_input_tokens > 0 and share.later_share > 0.5


def test_the_replayed_cache_ignores_prefixes_below_the_minimum(anthropic_bodies):
    calls = replay(anthropic_bodies, "anthropic", lambda text: len(text), min_tokens=10**9)
    assert cache_share(calls).cached_tokens == 0
    calls = replay(anthropic_bodies, "anthropic", lambda text: len(text), min_tokens=1)
    firsts = [c for c in calls if c.round == 1]
    # A role's first call on the second instance still finds the role's instructions cached.
    assert firsts[0].cached_tokens == 0 and any(c.cached_tokens for c in firsts[3:])


@pytest.mark.parametrize("text, end", [
    ("[[ ## question ## ]]\nQ\n\n[[ ## guidance ## ]]\ng", len("[[ ## question ## ]]\nQ\n\n")),
    ("[[ ## question ## ]]\nQ only", len("[[ ## question ## ]]\nQ only")),
    ("[[ ## history ## ]]\nh\n[[ ## question ## ]]\nQ", 0),
    ("no fields at all", 0),
])
def test_stable_prefix_ends_at_the_first_changing_field(text, end):
    assert stable_prefix_end(text) == end


def test_messages_already_in_blocks_are_left_alone():
    messages = [{"role": "system", "content": [{"type": "text", "text": "s"}]},
                {"role": "user", "content": [{"type": "image_url", "image_url": {"url": "x"}}]}]
    assert with_breakpoints(messages) == messages



def test_the_cache_share_benchmark_prints_a_row_per_task_and_protocol(capsys):
    from csp.bench.cache_share import main

    assert main(["--tasks", "gridworld", "boxnet3d", "--protocols", "openai", "--rounds", "2"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("Prefixes cached from 1024 tokens on")
    [row] = [line for line in lines if line.startswith("| gridworld | openai |")]
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[3] == "8" and cells[8] in ("met", "not met") and cells[9].endswith("%")  # 2 instances x 4 calls
    assert "| boxnet3d | (closed loop: not measured) |" in lines
