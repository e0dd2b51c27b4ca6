"""Gridworld: validator rules, parser robustness, generator, frozen instances and the exact solver."""

from __future__ import annotations

import json
from collections import deque
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from csp.tasks import store
from csp.tasks.base import Action, IllegalAction, ParseError, Scoring
from csp.tasks.gridworld.task import Gridworld, GridworldInstance, GridworldTier, free_graph, parse_cell

TASK = Gridworld()
FROZEN_DIR = Path(__file__).resolve().parents[2] / "tasks" / "gridworld" / "instances"
SPEC = store.load_spec("gridworld", Path(__file__).resolve().parents[2] / "tasks" / "gridworld.yaml")

# 3 x 3 grid, obstacle in the middle, start top-left, goals at two other corners:
#   S . G
#   . # .
#   G . .
SMALL = GridworldInstance(
    task="gridworld", id="x", tier=1, seed=0, rows=3, cols=3,
    obstacles=["C2,2"], goals=["C1,3", "C3,1"], start="C1,1",
)
GOOD = ["C1,1", "C1,2", "C1,3", "C1,2", "C1,1", "C2,1", "C3,1"]


def frozen() -> list[GridworldInstance]:
    return [store.read_instance(TASK, p) for p in sorted(FROZEN_DIR.glob("*.yaml"))]


def verdict(cells: object, scoring: Scoring = Scoring.STRICT, instance: GridworldInstance = SMALL):
    return TASK.check(instance, json.dumps(cells), scoring)


def test_good_walk_is_valid_with_its_cost() -> None:
    v = verdict(GOOD)
    assert v.valid and v.code == "ok" and v.metrics["cost"] == 6


@pytest.mark.parametrize(
    ("cells", "code", "step"),
    [
        ([], "empty_plan", None),
        (["C1,1", "C1-2"], "bad_cell_name", 1),
        (["C1,1", "C1,2", "C0,2"], "off_grid", 2),
        (["C1,1", "C1,2", "C1,4"], "off_grid", 2),
        (["C-1,1"], "off_grid", 0),
        (["C1,2", "C1,3", "C1,2", "C1,1", "C2,1", "C3,1"], "wrong_start", 0),
        (["C1,1", "C1,2", "C1,2", "C1,3", "C1,2", "C1,1", "C2,1", "C3,1"], "stayed_in_place", 2),
        (["C1,1", "C1,2", "C1,3", "C2,3", "C3,3", "C3,2", "C3,1", "C1,1"], "not_adjacent", 7),
        (["C1,1", "C2,2", "C3,1"], "not_adjacent", 1),
        (["C1,1", "C1,2", "C2,2", "C3,2", "C3,1", "C2,1", "C1,1", "C1,2", "C1,3"], "obstacle", 2),
        (["C1,1", "C1,2", "C1,3"], "goals_missed", 2),
    ],
)
def test_each_rule_has_its_code(cells: list[str], code: str, step: int | None) -> None:
    v = verdict(cells)
    assert (v.valid, v.code, v.step) == (False, code, step), v.message
    assert v.message
    assert not verdict(cells, Scoring.PAPER).valid


def test_scorings_agree_on_canonical_spellings() -> None:
    # Revisits, a walk that goes on after the last goal and detours are legal in both.
    extra = GOOD + ["C3,2", "C3,3"]
    assert verdict(extra, Scoring.STRICT).valid and verdict(extra, Scoring.PAPER).valid
    for cells in (["C1,1", "C1,1", "C1,2"], ["C1,1", "C2,2"], ["C1,1"], ["C1,1", "C1,2", "C2,2"]):
        assert not verdict(cells, Scoring.STRICT).valid and not verdict(cells, Scoring.PAPER).valid


# Walks through the obstacle C2,2 written in spellings of C2,2: shorter than any legal walk.
_THROUGH = ["C1,1", "C1,2", "{}", "C3,2", "C3,1", "C2,1", "C1,1", "C1,2", "C1,3"]


@pytest.mark.parametrize("spelling", ["C02,2", "C2,02", "c2,2", "C2, 2", " C2 ,2 ", "Ｃ２，２", "C２,2"])
def test_a_spelling_of_an_obstacle_is_the_obstacle(spelling: str) -> None:
    cells = [c.format(spelling) for c in _THROUGH]
    v = verdict(cells)
    assert (v.valid, v.code, v.step) == (False, "obstacle", 2), v.message
    assert not verdict(cells, Scoring.PAPER).valid  # the published table knows only `C2,2`


def test_zero_padded_start_and_goals_are_read() -> None:
    padded = ["C01,01", "C1,2", "C01,3", "C1, 2", "c1,1", "C2,1", "C03,01"]
    v = verdict(padded)
    assert v.valid and v.metrics["cost"] == 6
    assert verdict(padded, Scoring.PAPER).code == "wrong_start"


_SPELLINGS = [
    lambda r, c: f"C{r},{c}", lambda r, c: f"C0{r},{c}", lambda r, c: f"c{r},{c}", lambda r, c: f"C{r}, {c}",
    lambda r, c: "C" + f"{r},{c}".translate(str.maketrans("0123456789,", "０１２３４５６７８９，")),
]


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 4), st.integers(0, 4)), min_size=1, max_size=10), st.data())
def test_every_spelling_read_gives_the_canonical_verdict(walk: list[tuple[int, int]], data) -> None:
    canonical = [f"C{r},{c}" for r, c in walk]
    respelt = [data.draw(st.sampled_from(_SPELLINGS))(r, c) for r, c in walk]
    want, got = verdict(canonical), verdict(respelt)
    assert (got.valid, got.code, got.step, got.metrics.get("cost")) == (want.valid, want.code, want.step,
                                                                         want.metrics.get("cost"))


@pytest.mark.parametrize(
    ("text", "code"),
    [
        (json.dumps(GOOD), "ok"),
        ("<<<" + json.dumps(GOOD) + ">>>", "ok"),
        ("Plan: <<<" + json.dumps(GOOD) + ">>> then <<<[]>>>", "ok"),  # the first span counts
        ('<<<["C1,1"]>>> first try, then <<<' + json.dumps(GOOD) + ">>>", "goals_missed"),
        ("<<<" + repr(GOOD) + ">>>", "ok"),
        ("<<<```json\n" + json.dumps(GOOD) + "\n```>>>", "malformed"),
        ("Here is the walk " + json.dumps(GOOD), "empty_plan"),  # no span: `[]`
        ("<<<" + json.dumps(tuple(GOOD)).replace("[", "(").replace("]", ")") + ">>>", "wrong_type"),
        ("<<<{[1]: 2}>>>", "published_crash"),
        ("{[1]: 2}", "published_crash"),
        ("<<<" + "[" * 3000 + ">>>", "malformed"),
    ],
)
def test_paper_is_the_published_checker_format_included(text: str, code: str) -> None:
    assert TASK.check(SMALL, text, Scoring.PAPER).code == code


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("", "malformed"),
        ("I would go right, then down.", "malformed"),
        ('<<<["C1,1", "C1,2"', "malformed"),
        ('{"C1,1": "C1,2"}', "wrong_type"),
        ("[1, 2, 3]", "wrong_type"),
        ('[["C1,1"], "C1,2"]', "wrong_type"),
        ('["C1,1", null]', "wrong_type"),
        ('["D1,1", "C1,2"]', "bad_cell_name"),
        ('["C1,1", "C1.2"]', "bad_cell_name"),
        ('["C1,1", "C１,٢"]', "bad_cell_name"),
        ("<<<" + "[" * 3000 + ">>>", "malformed"),
        ("<<<" + "{" * 100000 + ">>>", "malformed"),
        ('["C1,1", "C1,2\x00"]', "malformed"),
        ('["C1,1", "\udcff"]', "bad_cell_name"),
        ('["C1,1", "C1,-2"]', "off_grid"),
        ('["C1,1", "C9,9"]', "off_grid"),
    ],
)
def test_malformed_answers_are_invalid_verdicts(text: str, code: str) -> None:
    v = TASK.check(SMALL, text)
    assert not v.valid and v.code == code


def test_parser_tolerates_fences_prose_and_python_literals() -> None:
    fenced = "Plan below.\n<<<```json\n" + json.dumps(GOOD) + "\n```>>>\nDone."
    assert TASK.check(SMALL, fenced).valid
    assert TASK.check(SMALL, "<<<" + repr(GOOD) + ">>> that is all").valid
    assert TASK.check(SMALL, '<<<["C1,1"]>>> first try, then <<<' + json.dumps(GOOD) + ">>>").valid
    assert TASK.check(SMALL, "<<<" + json.dumps(GOOD) + ">>>\nI wrapped it in <<< and >>>.").valid
    assert TASK.check(SMALL, "Costs [1, 1.05] aside, <<<" + json.dumps(GOOD) + ">>>").valid
    assert TASK.check(SMALL, "Costs [1, 1.05] aside, the walk is " + json.dumps(GOOD)).valid


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=60) | st.lists(st.text(max_size=6), max_size=8).map(json.dumps))
def test_validator_never_raises(text: str) -> None:
    v = TASK.check(SMALL, text)
    assert v.code != "validator_error"


def test_prompt_states_the_instance_and_its_example_parses_and_is_legal() -> None:
    inst = frozen()[0]
    text = TASK.prompt(inst)
    for cell in [inst.start, *inst.goals, *inst.obstacles]:
        assert cell in text
    example = text[text.rindex("<<<") :]
    tiny = GridworldInstance(task="gridworld", id="e", tier=1, seed=0, rows=2, cols=2, obstacles=[],
                             goals=["C2,2"], start="C1,1")
    assert not isinstance(TASK.parse(example), ParseError)
    assert TASK.check(tiny, example).valid


def test_generator_is_deterministic_and_respects_the_tier() -> None:
    for tier in range(1, len(SPEC.tiers) + 1):
        params = SPEC.tier_params(tier, GridworldTier)
        a = TASK.generate(SPEC, tier, 12345, "t_x")
        assert a == TASK.generate(SPEC, tier, 12345, "t_x")
        assert (a.rows, a.cols, len(a.goals), len(a.obstacles)) == (params.rows, params.cols, params.goals,
                                                                   params.obstacles)
        cells = [a.start, *a.goals, *a.obstacles]
        assert len(set(cells)) == len(cells)


def test_published_tiers_are_in_the_spec() -> None:
    tiers = [tuple(t.model_dump().values()) for t in SPEC.tiers]
    assert tiers == [(4, 4, 4, 5), (4, 5, 4, 5), (5, 5, 4, 5), (5, 5, 6, 8), (5, 6, 7, 10), (6, 6, 7, 10),
                     (6, 7, 7, 10)]
    assert SPEC.per_tier == 20


def test_frozen_instances_match_regeneration_and_are_distinct_and_solvable() -> None:
    stored = frozen()
    regenerated = list(store.generate_instances(TASK, SPEC))
    assert len(stored) == len(regenerated) == 140
    for old, new in zip(stored, regenerated, strict=True):
        assert old.model_dump(exclude={"reference"}) == new.model_dump(exclude={"reference"})
        new.reference = old.reference
        assert (FROZEN_DIR / f"{old.id}.yaml").read_text() == store.instance_to_yaml(new)
        assert set(old.goals) <= _reachable(old)
    assert len({inst.content_key() for inst in stored}) == 140


def _reachable(instance: GridworldInstance) -> set[str]:
    import networkx as nx

    return set(nx.node_connected_component(free_graph(instance), instance.start))


def test_frozen_references_are_valid_under_both_scorings_and_proven() -> None:
    for inst in frozen():
        ref = inst.reference
        assert ref is not None and ref.proven and ref.lower_bound == ref.cost
        for scoring in Scoring:
            v = TASK.check(inst, ref.answer, scoring)
            assert v.valid and v.metrics["cost"] == ref.cost, (inst.id, v)


def _brute_force_cost(instance: GridworldInstance) -> int:
    """Fewest moves by BFS over (cell, goals visited) states: an independent optimality check."""
    goals = {g: i for i, g in enumerate(instance.goals)}
    graph = free_graph(instance)
    full = (1 << len(goals)) - 1
    first = (instance.start, 1 << goals[instance.start] if instance.start in goals else 0)
    seen, queue = {first}, deque([(first, 0)])
    while queue:
        (cell, mask), d = queue.popleft()
        if mask == full:
            return d
        for nxt in graph.neighbors(cell):
            state = (nxt, mask | (1 << goals[nxt] if nxt in goals else 0))
            if state not in seen:
                seen.add(state)
                queue.append((state, d + 1))
    raise AssertionError("unsolvable")


def test_solver_is_optimal_against_state_space_bfs() -> None:
    for inst in frozen():
        ref = TASK.solve(inst)
        assert ref.cost == _brute_force_cost(inst), inst.id
        assert TASK.check(inst, ref.answer).valid


def test_incremental_interface_replays_the_reference() -> None:
    inst = frozen()[-1]
    cells = json.loads(inst.reference.answer)
    state = TASK.initial_state(inst)
    assert TASK.distance_to_goal(inst, state) <= inst.reference.cost
    steps = []
    for cell in cells[1:]:
        assert cell in {a.text for a in TASK.legal_actions(inst, state)}
        action = Action(text=cell, data=cell)
        state = TASK.apply_step(inst, state, [action])
        steps.append([action])
    assert TASK.is_goal(inst, state) and TASK.distance_to_goal(inst, state) == 0
    assert TASK.check(inst, TASK.assemble(inst, steps)).valid
    assert "none" in TASK.describe_state(inst, state)


def test_incremental_interface_rejects_illegal_moves() -> None:
    state = TASK.initial_state(SMALL)
    with pytest.raises(IllegalAction) as err:
        TASK.apply_step(SMALL, state, [Action(text="C2,2", data="C2,2")])
    assert err.value.code == "not_adjacent"
    state = TASK.apply_step(SMALL, state, [Action(text="C1,2", data="C1,2")])
    with pytest.raises(IllegalAction) as err:
        TASK.apply_step(SMALL, state, [Action(text="C2,2", data="C2,2")])
    assert err.value.code == "obstacle"
    assert {a.text for a in TASK.legal_actions(SMALL, state)} == {"C1,1", "C1,3"}


def test_parse_cell() -> None:
    assert parse_cell("C3,12") == (3, 12)
    assert parse_cell("C3, 12") == parse_cell("c03,12") == parse_cell("Ｃ３，１２") == (3, 12)
    assert parse_cell("C3;12") is None and parse_cell("C٣,12") is None
