"""Prompt caching on the wire: Anthropic breakpoints after each role's stable prefix, byte-identical across rounds
and instances; none when turned off; OpenAI requests stable-first without any marking. With `method.history=append`
(the default) every round's request starts with the previous round's whole request, byte for byte."""

from __future__ import annotations

import json
from collections import defaultdict
from itertools import pairwise

import pytest
from wire_support import WIRES, settings_for, wire_overrides

from csp.lm.cache import MAX_BREAKPOINTS, breakpoints, stable_prefix_end, with_breakpoints
from csp.lm.cache_replay import _text, _unmarked, cache_share, replay
from csp.run.evaluation import Evaluation
from csp.run.results import RESULTS_FILE, ResultsFile
from csp.testing.fake_openai import oracle_responder
from csp.testing.multiround import always_continue

IDS = "ids=[t1_00,t2_00]"
LATEST = "method.history=latest"


def _run(config, out, *extra, rounds=2):
    """Two gridworld instances, all rounds made, against the config's loopback server; the bodies it got."""
    wire = WIRES[config]
    with wire.server(always_continue(oracle_responder("gridworld"))) as server:
        settings = settings_for(*wire_overrides(wire, server.base_url, "runner.concurrency=1",
                                                f"method.max_rounds={rounds}", *extra), IDS)
        records = Evaluation(settings, out, echo=lambda _: None).run()
    assert [r.rounds for r in records] == [rounds] * len(records)
    return server.requests


@pytest.fixture(scope="module")
def anthropic_bodies(tmp_path_factory):
    import os

    os.environ.setdefault(WIRES["claude"].key_env, "sk-loopback")
    return _run("claude", tmp_path_factory.mktemp("anthropic"), LATEST)


@pytest.fixture(scope="module")
def conversations(tmp_path_factory):
    """Three rounds of the default layout (append) on both protocols: the bodies, and the runs' method labels."""
    import os

    out = {}
    for config in ("claude", "gpt4o"):
        os.environ.setdefault(WIRES[config].key_env, "sk-loopback")
        folder = tmp_path_factory.mktemp(config)
        bodies = _run(config, folder, rounds=3)
        out[config] = (bodies, {r.method_label for r in ResultsFile(folder / RESULTS_FILE).read()})
    return out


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
    plain = _run("claude", tmp_path, LATEST, "model.prompt_cache=false")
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
    bodies = _run("gpt4o", tmp_path, LATEST)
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
    assert lines[0].startswith("method.history=append, 2 rounds, oracle replies. Prefixes cached from 1024 tokens on")
    [row] = [line for line in lines if line.startswith("| gridworld | openai |")]
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[3] == "8" and cells[8] in ("met", "not met") and cells[9].endswith("%")  # 2 instances x 4 calls
    assert cells[10].startswith("$") and " / $" in cells[10]  # the input tokens priced without and with a cache
    assert "| boxnet3d | (closed loop: not measured) |" in lines


def test_the_benchmark_measures_replies_of_the_estimates_lengths_too(capsys):
    from csp.bench.cache_share import main

    assert main(["--tasks", "gridworld", "boxnet3d", "--protocols", "anthropic", "--replies", "assumed"]) == 0
    lines = capsys.readouterr().out.splitlines()
    for task in ("gridworld", "boxnet3d"):  # the closed loop's first plan too: the stand-in answers any scene
        [row] = [line for line in lines if line.startswith(f"| {task} | anthropic |")]
        cells = [c.strip() for c in row.strip("|").split("|")]
        assert cells[3] == "14" and int(cells[7].rstrip("%")) > 0  # 2 instances x 7 calls; later rounds find a cache


def _by_conversation(bodies, protocol):
    """Each role's requests on each instance, in the order sent (the role from the system prompt, the instance
    from the conversation's first turn)."""
    groups = defaultdict(list)
    for body in bodies:
        system = _text(body["system"]) if protocol == "anthropic" else body["messages"][0]["content"]
        first_user = next(m for m in body["messages"] if m["role"] == "user")
        groups[(system, _text(first_user["content"])[:stable_prefix_end(_text(first_user["content"]))])].append(body)
    return groups


def _blocks(message):
    """A message's content blocks (a plain string is one text block to the provider)."""
    content = message["content"]
    return [{"type": "text", "text": content}] if isinstance(content, str) else content


def _wire(body, protocol):
    """A request's content as sent, in order; Anthropic's breakpoint markers aside (they move to the newest turn)."""
    if protocol == "anthropic":
        return json.dumps([[_unmarked(b) for b in body["system"]],
                           *([m["role"], [_unmarked(b) for b in _blocks(m)]] for m in body["messages"])])
    return json.dumps(body["messages"])


@pytest.mark.parametrize("config, protocol", [("claude", "anthropic"), ("gpt4o", "openai")])
def test_each_round_starts_with_the_previous_rounds_whole_request(conversations, config, protocol):
    bodies, _ = conversations[config]
    groups = _by_conversation(bodies, protocol)
    assert len(groups) == 6  # three roles on two instances
    rounds = sorted(len(g) for g in groups.values())
    assert rounds == [2, 2, 2, 2, 3, 3]  # TaskLLM in every round; CheckLLM and SteerLLM before the last
    for group in groups.values():
        for before, after in pairwise(group):
            old, new = _wire(before, protocol), _wire(after, protocol)
            assert new.startswith(old[:-1]) and len(new) > len(old)  # byte for byte, then the new turns
            assert len(after["messages"]) == len(before["messages"]) + 2  # the reply, then the new round
            assert after["messages"][-2]["role"] == "assistant"


def test_a_conversation_marks_where_the_previous_round_ended_within_four_breakpoints(conversations):
    bodies, _ = conversations["claude"]
    for group in _by_conversation(bodies, "anthropic").values():
        for i, body in enumerate(group):
            assert breakpoints([{"content": body["system"]}, *body["messages"]]) <= MAX_BREAKPOINTS
            assert "cache_control" in body["system"][-1] and "cache_control" in body["messages"][0]["content"][0]
            end = _blocks(body["messages"][-1])[-1]
            # Written for the next round, except by the role's last call, which no round extends.
            assert ("cache_control" in end) == (i < len(group) - 1) or len(body["messages"]) == 1
            if i:
                ended = len(group[i - 1]["messages"]) - 1
                assert "cache_control" in _blocks(body["messages"][ended])[-1]  # read: the previous request


@pytest.mark.parametrize("config, protocol", [("claude", "anthropic"), ("gpt4o", "openai")])
def test_every_later_round_finds_the_previous_request_cached(conversations, config, protocol):
    bodies, _ = conversations[config]
    calls = replay(bodies, protocol, lambda text: len(text), min_tokens=1)
    previous = {}
    for call in calls:
        key = (call.role, call.question)
        if call.round >= 2:
            assert call.cached_tokens == previous[key]
        previous[key] = call.input_tokens
    share = cache_share(calls)
    assert share.later_share > 0.6


def test_the_layout_is_in_the_method_label(conversations, anthropic_bodies, tmp_path):
    from csp.run.compose import compose_settings
    from csp.run.labels import method_label

    assert all(labels == {"csp"} for _, labels in conversations.values())  # the default
    assert method_label(compose_settings("+task=gridworld", LATEST).method.params()) == "csp[history=latest]"
    assert method_label(compose_settings("+task=gridworld", "method=csp_no_checker", LATEST).method.params()) == (
        "csp[history=latest,use_checker=false]")
    with pytest.raises(ValueError, match="history must be"):
        from csp.methods.csp import CodeAsSymbolicPlanner
        from csp.tasks.base import get_task

        CodeAsSymbolicPlanner(get_task("gridworld"), history="newest")
