"""BoxNet-v2: every validator rule, the paper scoring, malformed answers, generator, frozen references, solver."""

from __future__ import annotations

import json
from collections import deque
from itertools import product

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from csp.tasks.base import IllegalAction, Scoring, get_task
from csp.tasks.boxnet_v2.task import BoxnetV2Instance
from csp.tasks.store import generate_instances, load_instances, load_spec

TASK = get_task("boxnet_v2")


def make(initial: dict, goal: dict, rows: int = 2, cols: int = 3) -> BoxnetV2Instance:
    return BoxnetV2Instance(task="boxnet_v2", id="x", tier=1, seed=0, rows=rows, cols=cols, initial=initial, goal=goal)


@pytest.fixture
def inst() -> BoxnetV2Instance:
    # box3 starts at its goal; box1 passes through box3's cell.
    return make({"box1": "C1,1", "box2": "C2,1", "box3": "C1,2"}, {"box1": "C1,3", "box2": "C2,2", "box3": "C1,2"})


S0 = {"box1": "C1,1", "box2": "C2,1", "box3": "C1,2"}
S1 = {"box1": "C1,2", "box2": "C2,2", "box3": "C1,2"}
S2 = {"box1": "C1,3", "box2": "C2,2", "box3": "C1,2"}


def answer(*states: dict) -> str:
    return json.dumps(list(states))


def test_good_plan_is_valid_under_both_scorings(inst):
    for scoring in Scoring:
        verdict = TASK.check(inst, answer(S0, S1, S2), scoring)
        assert verdict.valid and verdict.metrics["cost"] == 3, verdict


def test_a_box_may_leave_its_goal_and_return(inst):
    away = {**S1, "box3": "C2,2"}
    back = {**S2, "box3": "C1,2"}
    assert TASK.check(inst, answer(S0, away, back)).valid


DUPLICATE = ('[{"box1": "C1,1", "box2": "C2,1", "box3": "C1,2"}, {"box1": "C1,3", "box1": "C1,2", "box2": "C2,2", '
             '"box3": "C1,2"}, {"box1": "C1,3", "box2": "C2,2", "box3": "C1,2"}]')


@pytest.mark.parametrize("text, code", [
    ("[]", "empty_plan"),
    (DUPLICATE, "duplicate_box"),
    (answer(S0, {"box1": "C1,2", "box2": "C2,2"}, S2), "wrong_boxes"),
    (answer(S0, {**S1, "box4": "C1,1"}, S2), "wrong_boxes"),
    (answer(S0, {**S1, "box1": "goal"}, S2), "unknown_cell"),
    (answer(S0, {**S1, "box1": "C0,1"}, S2), "unknown_cell"),
    (answer(S0, {**S1, "box1": "C-1,1"}, S2), "unknown_cell"),
    (answer(S0, {**S1, "box1": "C3,1"}, S2), "unknown_cell"),
    (answer(S0, {**S1, "box1": "C1,4"}, S2), "unknown_cell"),
    (answer(S1, S2), "not_initial"),
    (answer(S0, S2), "not_adjacent"),
    (answer(S0, {**S0, "box2": "C1,2"}, S2), "not_adjacent"),
    (answer(S0, S1, {"box1": "C1,3", "box2": "C2,2", "box3": "C1,1"}), "cell_conflict"),
    (answer(S0, S1), "not_goal"),
    (answer(S0), "not_goal"),
])
def test_each_rule_has_its_code(inst, text, code):
    verdict = TASK.check(inst, text, Scoring.STRICT)
    assert not verdict.valid and verdict.code == code, verdict
    if code != "duplicate_box":  # paper scoring applies the same rules (with coarser codes)
        assert not TASK.check(inst, text, Scoring.PAPER).valid


def test_paper_keeps_the_last_duplicate_key(inst):
    assert TASK.check(inst, DUPLICATE, Scoring.PAPER).valid
    assert TASK.check(inst, DUPLICATE, Scoring.STRICT).code == "duplicate_box"


@pytest.mark.parametrize("text", [
    "", "I cannot solve this.", "[{", '{"box1": "C1,1"}', "[1, 2]", '[{"box1": 3}]', "[[\"box1\", \"C1,1\"]]",
    "<<<[{'box1': C1,1}]>>>",
])
def test_malformed_answers_are_verdicts(inst, text):
    verdict = TASK.check(inst, text)
    assert not verdict.valid and verdict.code == "malformed", verdict
    assert not TASK.check(inst, text, Scoring.PAPER).valid


@pytest.mark.parametrize(("text", "code"), [
    ("<<<" + answer(S0, S1, S2) + ">>>", "ok"),
    (answer(S0, S1, S2), "ok"),
    ("<<<" + repr([S0, S1, S2]) + ">>>", "malformed"),
    ("<<<```json\n" + answer(S0, S1, S2) + "\n```>>>", "malformed"),
    ("<<<" + answer(S0, S1, S2).replace("C1,2", "C1, 2") + ">>>", "not_initial"),
    ("<<<" + answer(S0, S1, S2).replace('"box1"', '"Box1"') + ">>>", "wrong_boxes"),
    ("<<<" + answer(S0, S1, S2) + ">>> wrapped in <<< and >>>", "malformed"),
    ("<<<" + answer(S0, {**S1, "box1": "goal"}, S2) + ">>>", "not_at_goal"),
    ("<<<" + answer(S0, {**S1, "box1": ["C1,2"]}, S2) + ">>>", "not_adjacent"),
    ("<<<5>>>", "published_crash"),
])
def test_paper_is_the_published_checker_format_included(inst, text, code):
    assert TASK.check(inst, text, Scoring.PAPER).code == code


@pytest.mark.parametrize("text", [
    "Costs [1, 2] aside:\n<<<" + answer(S0, S1, S2) + ">>>\nI wrapped it in <<< and >>>.",
    "<<<" + answer(S0, S1, S2).replace('"box1"', '"Box 01"').replace("C1,2", "c1, 2") + ">>>",
    "<<<" + json.dumps([S0, S1, S2], ensure_ascii=False).replace("C1,3", "Ｃ１，３") + ">>>",
])
def test_strict_reads_ordinary_llm_formatting(inst, text):
    verdict = TASK.check(inst, text)
    assert verdict.valid and verdict.metrics["cost"] == 3, verdict


@pytest.mark.parametrize("text", [
    "[{'box1': 'C1,1', 'box1': 'C1,1', 'box2': 'C2,1', 'box3': 'C1,2'}]",
    '[{"box1": "C1,1", "Box 1": "C1,1", "box2": "C2,1", "box3": "C1,2"}]',
])
def test_repeated_keys_are_refused_in_every_notation(inst, text):
    assert TASK.check(inst, text).code == "duplicate_box"


_BOX_SPELLINGS = [str, str.upper, lambda b: b.replace("box", "Box 0")]
_CELL_SPELLINGS = [str, lambda c: c.replace(",", ", "), lambda c: "c0" + c[1:]]


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["C1,1", "C1,2", "C1,3", "C2,1", "C2,2", "C3,3"]),
                          st.sampled_from(["C1,1", "C1,2", "C1,3", "C2,1", "C2,2", "C2,3"]),
                          st.sampled_from(["C1,2", "C2,2", "C1,3"])), min_size=1, max_size=4), st.data())
def test_every_spelling_read_gives_the_canonical_verdict(states, data):
    inst = make({"box1": "C1,1", "box2": "C2,1", "box3": "C1,2"}, {"box1": "C1,3", "box2": "C2,2", "box3": "C1,2"})
    canonical = [dict(zip(("box1", "box2", "box3"), cells, strict=True)) for cells in states]
    respelt = [{data.draw(st.sampled_from(_BOX_SPELLINGS))(b): data.draw(st.sampled_from(_CELL_SPELLINGS))(c)
                for b, c in state.items()} for state in canonical]
    want, got = TASK.check(inst, answer(*canonical)), TASK.check(inst, answer(*respelt))
    assert (got.valid, got.code, got.step, got.metrics.get("cost")) == (want.valid, want.code, want.step,
                                                                         want.metrics.get("cost"))


def test_fences_prose_and_python_literals_are_read(inst):
    assert TASK.check(inst, "Here:\n```json\n" + answer(S0, S1, S2) + "\n```\nThat is all.").valid
    assert TASK.check(inst, "<<<" + repr([S0, S1, S2]) + ">>>").valid


# -- generator and frozen instances -----------------------------------------------------------
def test_generator_is_deterministic_and_respects_tiers():
    spec = load_spec("boxnet_v2")
    for tier, params in enumerate(spec.tiers, start=1):
        for seed in range(5):
            a = TASK.generate(spec, tier, 1000 * tier + seed, "t")
            assert a == TASK.generate(spec, tier, 1000 * tier + seed, "t")
            assert (a.rows, a.cols) == (params.rows, params.cols)
            assert params.min_boxes <= len(a.initial) <= params.max_boxes
            assert list(a.initial) == [f"box{k + 1}" for k in range(len(a.initial))]
            assert len(set(a.initial.values())) == len(set(a.goal.values())) == len(a.initial)
            assert a.initial != a.goal


def test_frozen_instances_match_regeneration_and_are_distinct():
    frozen = load_instances("boxnet_v2")
    fresh = list(generate_instances(TASK, load_spec("boxnet_v2")))
    assert len(frozen) == len(fresh) == 140
    strip = {"reference"}
    assert sorted(repr(i.model_dump(exclude=strip)) for i in frozen) == sorted(repr(i.model_dump(exclude=strip)) for i in fresh)
    assert len({i.content_key() for i in frozen}) == 140


def test_frozen_references_are_valid_and_proven():
    for inst in load_instances("boxnet_v2"):
        ref = inst.reference
        assert ref is not None and ref.proven and ref.lower_bound == ref.cost
        for scoring in Scoring:
            verdict = TASK.check(inst, ref.answer, scoring)
            assert verdict.valid and verdict.metrics["cost"] == ref.cost, (inst.id, scoring, verdict)


def test_prompt_example_parses_and_is_a_legal_start():
    inst = load_instances("boxnet_v2")[0]
    line = next(x for x in TASK.prompt(inst).splitlines() if x.startswith("[{"))
    verdict = TASK.check(inst, line)
    assert verdict.code == "not_goal"  # legal up to the goal check: a plan's beginning


# -- solver ------------------------------------------------------------------------------------
def _rc(cell: str) -> tuple[int, int]:
    r, c = cell[1:].split(",")
    return int(r), int(c)


def _legal(before: tuple[str, ...], after: tuple[str, ...]) -> bool:
    leavers = [a for a, b in zip(before, after, strict=True) if a != b]
    steps = [abs(_rc(a)[0] - _rc(b)[0]) + abs(_rc(a)[1] - _rc(b)[1]) for a, b in zip(before, after, strict=True)]
    return all(d <= 1 for d in steps) and len(leavers) == len(set(leavers))


def bfs_states(inst: BoxnetV2Instance) -> int:
    """Fewest states by breadth-first search over joint box positions (the rules written out afresh)."""
    boxes = list(inst.initial)
    start = tuple(inst.initial[b] for b in boxes)
    goal = tuple(inst.goal[b] for b in boxes)
    cells = [f"C{r},{c}" for r in range(1, inst.rows + 1) for c in range(1, inst.cols + 1)]
    seen = {start}
    queue = deque([(start, 1)])
    while queue:
        state, n = queue.popleft()
        if state == goal:
            return n
        for nxt in product(cells, repeat=len(boxes)):
            if nxt not in seen and _legal(state, nxt):
                seen.add(nxt)
                queue.append((nxt, n + 1))
    raise AssertionError("no plan")


def test_solver_beats_the_distance_bound_only_when_forced():
    # box1 and box3 must cross in C1,2 and cannot both leave it in the same step.
    crossing = make({"box1": "C1,1", "box2": "C1,2", "box3": "C1,3"}, {"box1": "C1,3", "box2": "C1,4", "box3": "C1,1"},
                    rows=1, cols=4)
    ref = TASK.solve(crossing, 10.0)
    assert ref.proven and ref.cost == 4 == bfs_states(crossing)
    assert "CP-SAT" in ref.bound_method


def test_solver_matches_brute_force_on_small_instances():
    tiny = [make({"box1": "C1,1", "box2": "C2,2"}, {"box1": "C2,2", "box2": "C1,1"}, rows=2, cols=2),
            make({"box1": "C1,2", "box2": "C1,1", "box3": "C2,1"}, {"box1": "C2,1", "box2": "C1,2", "box3": "C2,2"},
                 rows=2, cols=2)]
    for inst in tiny:
        ref = TASK.solve(inst, 10.0)
        assert ref.proven and ref.cost == bfs_states(inst)


def test_incremental_interface_round_trip(inst):
    state = TASK.initial_state(inst)
    pick = {(a.data[0], a.data[1]): a for a in TASK.legal_actions(inst, state)}
    steps = [[pick["box1", "C1,2"], pick["box2", "C2,2"]]]
    state = TASK.apply_step(inst, state, steps[0])
    pick = {(a.data[0], a.data[1]): a for a in TASK.legal_actions(inst, state)}
    steps.append([pick["box1", "C1,3"]])
    state = TASK.apply_step(inst, state, steps[1])
    assert TASK.is_goal(inst, state) and TASK.distance_to_goal(inst, state) == 0
    assert TASK.check(inst, TASK.assemble(inst, steps)).metrics["cost"] == 3
    crowded = TASK.apply_step(inst, TASK.initial_state(inst), steps[0])
    both = [a for a in TASK.legal_actions(inst, crowded) if a.robot == "ArmC1,2" and a.data[1] == "C1,1"]
    with pytest.raises(IllegalAction) as err:
        TASK.apply_step(inst, crowded, both)
    assert err.value.code == "cell_conflict"


def test_render_draws_instance_and_plan(tmp_path):
    from csp.report.render import UnreadableAnswer, render

    inst = load_instances("boxnet_v2")[-1]
    assert render("boxnet_v2", inst, inst.reference.answer, tmp_path / "a.png").stat().st_size > 0
    assert render("boxnet_v2", inst, inst.reference.answer, tmp_path / "b.gif", gif=True, frames=2).stat().st_size > 0
    with pytest.raises(UnreadableAnswer):  # an answer that is no plan is said to be one, never drawn as the instance
        render("boxnet_v2", inst, "not a plan", tmp_path / "c.png")
    assert not (tmp_path / "c.png").exists()


HOSTILE = ["<<<" + "[" * 3000 + ">>>", "<<<" + "{" * 100_000 + ">>>", "[{'a': '\x00'}]", "[{\"a\": \"\udcff\"}]",
           "\x1b[31m[{}]\x1b[0m", "[" * 50 + "{'x': 1}" + "]" * 50, "x" * 2_000_000, "<<<" * 1000 + ">>>" * 1000]


@pytest.mark.parametrize("text", HOSTILE, ids=range(len(HOSTILE)))
def test_hostile_text_is_a_verdict_never_an_exception(text):
    plan = TASK.parse(text)  # must not raise
    for scoring in Scoring:
        verdict = TASK.check(make({"box1": "C1,1"}, {"box1": "C1,2"}), text, scoring)
        assert not verdict.valid and verdict.code != "validator_error", (plan, verdict)
