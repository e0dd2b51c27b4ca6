"""Behaviour of the Blocksworld task: generator, parser, validator rules, reference solver and frozen set."""

from __future__ import annotations

import importlib.util
import random
from collections import deque

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from csp.tasks.base import Action, IllegalAction, ParseError, Scoring, get_task
from csp.tasks.blocksworld import search
from csp.tasks.blocksworld.models import BlocksworldInstance
from csp.tasks.store import generate_instances, load_instances, load_spec

TASK = get_task("blocksworld")
BOTH = (Scoring.STRICT, Scoring.PAPER)


def world(initial, goal) -> BlocksworldInstance:
    return BlocksworldInstance(task="blocksworld", id="x", tier=1, seed=0, initial=initial, goal=goal)


# stack1: A B, stack2: C, stack3: empty, stack4: D; goal stack1: A, stack2: B C D, stack3: empty.
SMALL = world([["A", "B"], ["C"], [], ["D"]], [["A"], ["B", "C", "D"], []])
SOLUTION = "Move C from 2 to 3\nMove B from 1 to 2\nMove C from 3 to 2\nMove D from 4 to 2"


def verdict(answer: str, scoring: Scoring = Scoring.STRICT, inst: BlocksworldInstance = SMALL):
    return TASK.check(inst, answer, scoring)


@pytest.mark.parametrize("scoring", BOTH)
def test_solution_is_valid_with_its_cost(scoring):
    v = verdict(f"<<<{SOLUTION}>>>", scoring)
    assert v.valid and v.code == "ok" and v.metrics["cost"] == 4


@pytest.mark.parametrize(
    ("answer", "code", "step"),
    [
        ("Move C from", "malformed", None),
        ("Move Z from 1 to 2", "unknown_block", 0),
        ("Move B from 1 to table", "unknown_stack", 0),
        ("Move C from 2 to 3\nMove B from 1 to 5", "unknown_stack", 1),
        ("Move B from 0 to 2", "unknown_stack", 0),
        ("Move B from -1 to 2", "unknown_stack", 0),
        ("Move C from 2 to 3\nMove A from 1 to 1", "same_stack", 1),
        ("Move C from 1 to 3", "wrong_source", 0),
        ("Move A from 1 to 3", "not_top_block", 0),
        ("Move C from 2 to 3\nMove B from 1 to 2", "goal_not_reached", 1),
    ],
)
def test_each_rule_has_its_code(answer, code, step):
    v = verdict(answer)
    assert not v.valid and v.code == code and v.step == step
    assert v.message


@pytest.mark.parametrize(
    ("answer", "code"),
    [
        (f"<<<{SOLUTION}>>>", "ok"),
        (f"<<<\n{SOLUTION}\n>>>", "ok"),
        (SOLUTION, "ok"),  # no span: the re-extraction is the text itself
        ("<<<" + SOLUTION.replace("from 1", "from stack1") + ">>>", "ok"),
        ("<<<Move C from 2 to 3\nMove C from 3 to 3\n" + SOLUTION.split("\n", 1)[1] + ">>>", "ok"),
        ("<<<1. " + SOLUTION + ">>>", "malformed"),
        ("<<<move C from 2 to 3>>>", "malformed"),
        ("<<<Move c from 2 to 3>>>", "not_top_block"),
        ("<<<Move C from stack 2 to 3>>>", "malformed"),
        ("<<<Move C from 2 to 3.>>>", "unknown_stack"),
        ("<<<Move C from 2 to 3\n\nMove B from 1 to 2>>>", "malformed"),
        ("<<<Here are the moves:\n" + SOLUTION + ">>>", "malformed"),
        ("<<<Move C from 02 to 3>>>", "unknown_stack"),
        ("<<<Move Z from 1 to 2>>>", "not_top_block"),
        ("<<<Move C from 2 to 3\nMove B from 1 to 2>>>", "goal_not_reached"),
    ],
)
def test_paper_is_the_published_checker_format_included(answer, code):
    assert verdict(answer, Scoring.PAPER).code == code


def test_fourth_stack_must_end_empty():
    # Everything right on the goal stacks except D, which stays on the extra stack4.
    inst = world([["A", "B"], ["C"], [], ["D"]], [["A"], ["B", "C"], ["D"]])
    v = verdict("Move C from 2 to 3\nMove B from 1 to 2\nMove C from 3 to 2", inst=inst)
    assert v.code == "goal_not_reached"
    assert verdict("Move C from 2 to 3\nMove B from 1 to 2\nMove C from 3 to 2\nMove D from 4 to 3", inst=inst).valid


@pytest.mark.parametrize(
    "answer",
    [
        "<<<\nmove c from stack2 to stack3\nMove B from Stack 1 to stack 2\nMove C from 3 to 2\nMove D from 4 to 2.\n>>>",
        "Here is my plan.\n<<<```\n1. Move C from 2 to 3\n2. Move B from 1 to 2\n3. Move C from 3 to 2\n"
        "4. Move D from 4 to 2\n```>>>\nDone.",
        "<<<Step 1: Move C from 2 to 3, Move B from 1 to 2\nThen:\nMove C from 3 to 2; Move D from 4 to 2>>>",
        "Move the blocks as follows:\nMove C from 2 to 3\nMove B from 1 to 2\nMove C from 3 to 2\nMove D from 4 to 2",
        "<<<\n- **Move C from 2 to 3**\n- **Move B from 1 to 2**\n- **Move C from 3 to 2**\n- **Move D from 4 to 2**\n>>>",
        "<<<Move sequence from start to goal:\n" + SOLUTION + ">>>",
        "<<<" + SOLUTION + ">>>\nI wrapped the moves in <<< and >>> as asked.",
        "<<<Move Ｃ from ２ to 03\nMove b from stack01 to 2\n`Move C from 3 to 2`\n*Move D from 4 to 2*>>>",
    ],
)
def test_parser_tolerates_format_variants(answer):
    v = verdict(answer)
    assert v.valid and v.metrics["cost"] == 4, v.message


def test_a_header_that_names_stack_numbers_is_a_move():
    assert verdict("Move A from 1 to 3:").code == "not_top_block"


@pytest.mark.parametrize(
    "answer",
    ["", "   ", "I cannot solve this.", "[1, 2, 3]", '{"move": "B"}', "<<<>>>", "Move", "Move B from 1",
     "Move 3 from 1 to 2", "Move B from 99999999999999999999 to 2", "Move B from 1 to 2 \u2603 to",
     "Move \u00c9 from 1 to 2", "Move B from one to two", "<<<" + "[" * 3000 + ">>>", "Move B\x00 from 1 to 2",
     "Move \udcff from 1 to 2", "\x1b[31mMove B from 1 to 2\x1b[0m"],
)
def test_malformed_answers_are_verdicts(answer):
    for scoring in BOTH:
        v = verdict(answer, scoring)
        assert not v.valid and v.code in {"malformed", "unknown_block", "unknown_stack", "goal_not_reached",
                                          "not_top_block"}


def test_parse_never_raises_on_odd_input():
    assert isinstance(TASK.parse(""), ParseError)
    assert isinstance(TASK.parse(12345), ParseError)
    assert isinstance(TASK.parse("x" * 2_000_000), ParseError)


def test_strict_and_paper_agree_on_canonical_answers_in_markers():
    answers = [SOLUTION, "Move A from 1 to 3", "Move C from 2 to 3\nMove B from 1 to 2", "Move Z from 1 to 2"]
    for answer in answers:
        assert verdict(answer, Scoring.STRICT).valid == verdict(f"<<<{answer}>>>", Scoring.PAPER).valid


_SPELL_BLOCK = [str, str.lower, lambda b: chr(ord(b) + 0xFEE0)]
_SPELL_STACK = [str, lambda k: f"stack{k}", lambda k: f"Stack {k}", lambda k: f"0{k}",
                lambda k: "".join(chr(ord(d) + 0xFEE0) for d in k)]
_SPELL_LINE = [str, lambda m: f"- **{m}**", lambda m: f"{m}.", lambda m: f"`{m}`"]


@settings(max_examples=80, deadline=None)
@given(st.lists(st.tuples(st.sampled_from("ABCDZ"), st.sampled_from("123450"), st.sampled_from("123450")),
                min_size=1, max_size=6),
       st.data())
def test_every_spelling_read_gives_the_canonical_verdict(moves, data):
    canonical = "\n".join(f"Move {b} from {s} to {d}" for b, s, d in moves)
    lines = []
    for b, s, d in moves:
        spell_b, spell_s, spell_d = (data.draw(st.sampled_from(_SPELL_BLOCK)), data.draw(st.sampled_from(_SPELL_STACK)),
                                     data.draw(st.sampled_from(_SPELL_STACK)))
        lines.append(data.draw(st.sampled_from(_SPELL_LINE))(f"move {spell_b(b)} from {spell_s(s)} to {spell_d(d)}"))
    want, got = verdict(canonical), verdict("<<<" + "\n".join(lines) + ">>>")
    assert (got.valid, got.code, got.step, got.metrics.get("cost")) == (want.valid, want.code, want.step,
                                                                         want.metrics.get("cost"))


def test_every_spelling_of_the_solution_is_accepted_at_its_cost():
    respelt = "\n".join(f"- **move {b.lower()} from stack 0{s} to {chr(ord(d) + 0xFEE0)}**"
                         for b, s, d in (line.split()[1::2] for line in SOLUTION.splitlines()))
    v = verdict(f"<<<{respelt}>>>")
    assert v.valid and v.metrics["cost"] == 4


def test_prompt_states_the_world_and_its_example_is_legal():
    text = TASK.prompt(SMALL)
    assert "stack1: A B" in text and "stack4: D" in text and "stack4 must be empty" in text
    assert "<<<" in text and "to table" not in text
    example = text.split("<<<")[1].split(">>>")[0]
    example_world = world([["A", "B"], [], ["C"]], [["A", "C"], ["B"], []])
    assert verdict(example, inst=example_world).valid


def test_format_answer_round_trips():
    plan = TASK.parse(SOLUTION)
    assert not isinstance(plan, ParseError)
    assert TASK.format_answer(SMALL, plan) == SOLUTION


# -- generator -----------------------------------------------------------------------------
SPEC = load_spec("blocksworld")


def test_generator_is_deterministic_and_respects_tiers():
    assert len(SPEC.tiers) == 14 and SPEC.per_tier == 10
    for tier in range(1, 15):
        params = SPEC.tiers[tier - 1]
        a = TASK.generate(SPEC, tier, 1234 + tier, "t")
        assert a == TASK.generate(SPEC, tier, 1234 + tier, "t")
        assert len(a.initial) == params.stacks and len(a.goal) == 3
        letters = [chr(65 + i) for i in range(params.blocks)]
        assert sorted(b for s in a.initial for b in s) == letters
        assert sorted(b for s in a.goal for b in s) == letters
        assert all(list(s) == sorted(s) for s in a.goal)
    assert {(t.blocks, t.stacks) for t in SPEC.tiers} == {(b, s) for b in range(5, 12) for s in (3, 4)}


def test_frozen_set_is_what_the_generator_makes():
    frozen = load_instances("blocksworld")
    fresh = list(generate_instances(TASK, SPEC))
    assert len(frozen) == len(fresh) == 140
    keep = lambda inst: inst.model_dump(exclude={"reference"})  # noqa: E731
    assert [keep(i) for i in frozen] == [keep(i) for i in sorted(fresh, key=lambda i: (i.tier, i.id))]
    assert len({i.content_key() for i in frozen}) == 140


def test_train_split_never_repeats_a_test_instance():
    test_keys = {i.content_key() for i in load_instances("blocksworld")}
    train = list(generate_instances(TASK, SPEC, "train"))
    assert train and not test_keys & {i.content_key() for i in train}


# -- references ----------------------------------------------------------------------------
def test_every_stored_reference_is_valid_and_consistent():
    for inst in load_instances("blocksworld"):
        ref = inst.reference
        assert ref is not None, inst.id
        for scoring in BOTH:
            v = TASK.check(inst, ref.answer, scoring)
            assert v.valid, (inst.id, v)
            assert v.metrics["cost"] == ref.cost
        assert ref.lower_bound <= ref.cost
        assert ref.proven == (ref.lower_bound == ref.cost)
        ints = [[ord(b) - 65 for b in s] for s in inst.initial]
        goal = [[ord(b) - 65 for b in s] for s in inst.goal_stacks()]
        assert search.lower_bound(ints, goal) <= ref.lower_bound


def _bfs_distances(goal, n_stacks):
    goal = search._goal_state(goal, n_stacks)
    dist = {goal: 0}
    queue = deque([goal])
    while queue:
        u = queue.popleft()
        for _move, v in search.successors(u):
            if v not in dist:
                dist[v] = dist[u] + 1
                queue.append(v)
    return dist


@pytest.mark.parametrize(("n_blocks", "n_stacks", "goals"), [(5, 3, 3), (4, 4, 3), (5, 4, 1)])
def test_bound_is_admissible_everywhere_in_small_worlds(n_blocks, n_stacks, goals):
    rng = random.Random(n_blocks * 10 + n_stacks)
    for _ in range(goals):
        goal = [[] for _ in range(3)]
        for b in range(n_blocks):
            goal[rng.randrange(3)].append(b)
        h = search.Heuristic(search._goal_state(tuple(map(tuple, goal)), n_stacks), n_blocks)
        for state, d in _bfs_distances(tuple(map(tuple, goal)), n_stacks).items():
            assert h(state) <= d, (state, goal)


def test_search_finds_the_bfs_optimum():
    rng = random.Random(7)
    for _ in range(6):
        goal = [[] for _ in range(3)]
        for b in range(5):
            goal[rng.randrange(3)].append(b)
        dist = _bfs_distances(tuple(map(tuple, goal)), 3)
        start = rng.choice(sorted(dist))
        result = search.solve(start, tuple(map(tuple, goal)), time_limit=10)
        assert result.proven and result.cost == dist[start] == len(result.moves)


def test_solve_reference_is_valid_and_tiny_budget_still_gives_a_plan():
    inst = load_instances("blocksworld")[-1]
    ref = TASK.solve(inst, budget_s=5)
    assert TASK.check(inst, ref.answer).valid and ref.proven and ref.cost == inst.reference.cost
    quick = TASK.solve(inst, budget_s=0.0)
    assert TASK.check(inst, quick.answer).valid
    assert quick.lower_bound <= inst.reference.cost <= quick.cost


# -- incremental interface -------------------------------------------------------------------
def test_incremental_interface_follows_a_plan_to_the_goal():
    state = TASK.initial_state(SMALL)
    assert not TASK.is_goal(SMALL, state) and TASK.distance_to_goal(SMALL, state) > 0
    steps = []
    for line in SOLUTION.splitlines():
        legal = {a.text: a for a in TASK.legal_actions(SMALL, state)}
        assert line in legal
        state = TASK.apply_step(SMALL, state, [legal[line]])
        steps.append([legal[line]])
    assert TASK.is_goal(SMALL, state) and TASK.distance_to_goal(SMALL, state) == 0
    assert verdict(TASK.assemble(SMALL, steps)).valid
    assert "stack2: B C D" in TASK.describe_state(SMALL, state)


def test_apply_step_rejects_illegal_moves_with_the_rule():
    state = TASK.initial_state(SMALL)
    with pytest.raises(IllegalAction) as err:
        TASK.apply_step(SMALL, state, [Action(text="Move A from 1 to 2")])
    assert err.value.code == "not_top_block"
    with pytest.raises(IllegalAction):
        TASK.apply_step(SMALL, state, [])


# -- the PDDL encoding used to compare with Fast Downward ------------------------------------
@pytest.mark.skipif(importlib.util.find_spec("up_fast_downward") is None, reason="Fast Downward not installed")
def test_fast_downward_agrees_on_an_easy_instance():
    from csp.tasks.blocksworld.bench import run_fast_downward

    inst = load_instances("blocksworld")[0]
    outcome = run_fast_downward(inst, 30)
    assert outcome.proven and outcome.cost == inst.reference.cost


# -- drawing -------------------------------------------------------------------------------
def test_drawing_replays_moves_and_writes_a_picture(tmp_path):
    from csp.report.render import render
    from csp.tasks.blocksworld.drawing import _played, duration

    plan = TASK.parse(SOLUTION)
    assert duration(SMALL, plan) == 4
    state, played, problem = _played(SMALL, plan, 2.0)
    assert played == 2 and problem == "" and state == (("A",), ("B",), ("C",), ("D",))
    bad = TASK.parse("Move C from 2 to 3\nMove A from 1 to 2")
    assert _played(SMALL, bad, None)[2] == "move 2: not_top_block"
    out = render("blocksworld", SMALL, SOLUTION, tmp_path / "bw.png")
    assert out.stat().st_size > 1000
