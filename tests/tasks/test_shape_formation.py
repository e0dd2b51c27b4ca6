"""Shape Formation: one answer per validator rule, malformed text, frozen references, regeneration,
the incremental interface and the drawer."""

from __future__ import annotations

import itertools
import json
import math
import pickle
import random
import statistics

import pytest
import yaml

from csp.tasks.base import IllegalAction, Scoring, get_task
from csp.tasks.shape_formation import plan as shape_plan
from csp.tasks.shape_formation.models import ShapeFormationInstance, ShapeFormationPlan, ShapeFormationTier
from csp.tasks.shape_formation.rules import grids_of, outline_of, scene_of
from csp.tasks.store import SpecError, load_instances, load_spec, spec_path

TASK = get_task("shape_formation")

# A hand-made table: a red circle of 4 boxes (phase j's points at 9 + 18 j + 90 i degrees), a blue line of 3.
SMALL = {
    "task": "shape_formation", "id": "hand", "tier": 1, "seed": 0,
    "table": [0.0, 0.0, 1.0, 1.0], "box_size": 0.04,
    "boxes": {"red_1": {"color": "red", "position": [0.1, 0.1]}, "red_2": {"color": "red", "position": [0.2, 0.1]},
              "red_3": {"color": "red", "position": [0.3, 0.1]}, "red_4": {"color": "red", "position": [0.4, 0.1]},
              "blue_1": {"color": "blue", "position": [0.6, 0.1]}, "blue_2": {"color": "blue", "position": [0.7, 0.1]},
              "blue_3": {"color": "blue", "position": [0.8, 0.1]}},
    "bowls": {"bowl_1": {"center": [0.8, 0.8], "radius": 0.05}},
    "shapes": [{"type": "circle", "color": "red", "center": [0.3, 0.6], "radius": 0.12},
               {"type": "line", "color": "blue", "start": [0.6, 0.4], "end": [0.9, 0.4]}],
    "arm": {"home": [0.5, 0.0], "v_max": 1.0, "handle_time": 0.25},
    "t_max": 25.0, "phases": 5, "on_shape_tolerance": 0.004, "spacing_band": [0.8, 1.2],
}


def at_angle(deg: float, radius: float = 0.12) -> list[float]:
    a = math.radians(deg)
    return [0.3 + radius * math.cos(a), 0.6 + radius * math.sin(a)]


GOOD = [  # phase 2 on the circle (45, 135, 225, 315 degrees), the line's three points
    {"box": "red_1", "place": at_angle(45)}, {"box": "red_2", "place": at_angle(135)},
    {"box": "red_3", "place": at_angle(225)}, {"box": "red_4", "place": at_angle(315)},
    {"box": "blue_1", "place": [0.6, 0.4]}, {"box": "blue_2", "place": [0.75, 0.4]},
    {"box": "blue_3", "place": [0.9, 0.4]},
]


def small(**changes) -> ShapeFormationInstance:
    return ShapeFormationInstance.model_validate({**SMALL, **changes})


def answer(moves) -> str:
    return "<<<" + json.dumps(moves) + ">>>"


def with_move(k: int, **change) -> list[dict]:
    moves = [dict(m) for m in GOOD]
    moves[k] = {**moves[k], **change}
    return moves


def moved_start(name: str, position: list[float]) -> dict:
    boxes = {**SMALL["boxes"], name: {**SMALL["boxes"][name], "position": position}}
    return {"boxes": boxes}


@pytest.fixture(scope="module")
def frozen():
    return load_instances("shape_formation")


def test_good_plan_is_valid_and_costs_its_timeline():
    inst = small()
    verdict = TASK.check(inst, answer(GOOD))
    assert verdict.valid, verdict.message
    pos, total = (0.5, 0.0), 0.0
    for m in GOOD:
        start = SMALL["boxes"][m["box"]]["position"]
        total += math.dist(pos, start) + math.dist(start, m["place"]) + 0.5
        pos = m["place"]
    assert verdict.metrics["cost"] == pytest.approx(total)


BROKEN = [  # (instance changes, moves, code, step): each breaks exactly one rule
    ({}, GOOD + [{"box": "purple_1", "place": [0.6, 0.4]}], "unknown_box", 7),
    ({}, GOOD + [{"box": "red_1", "place": at_angle(45)}], "box_moved_twice", 7),
    ({}, with_move(0, place=at_angle(0)), "off_grid", 0),  # on the outline, between two phases
    ({}, with_move(0, place=at_angle(45, 0.128)), "off_grid", 0),  # 8 mm outside the point
    ({}, with_move(1, place=at_angle(117)), "uneven_spacing", 1),  # phase 1 after red_1 took phase 2
    ({"table": [0.0, 0.0, 1.0, 0.7]}, GOOD, "off_table", 0),  # the 45-degree point's footprint leaves the table
    ({"bowls": {"bowl_1": {"center": [0.42, 0.72], "radius": 0.04}}}, GOOD, "on_bowl", 0),
    (moved_start("red_2", [0.4, 0.7]), GOOD, "overlap", 0),  # red_2 still waits under the point
    ({}, with_move(1, place=at_angle(45)), "overlap", 1),  # onto red_1, already placed there
    ({"t_max": 4.0}, GOOD, "over_time", 2),
    ({}, GOOD[:-1], "off_shape", None),  # blue_3 never moved
]


@pytest.mark.parametrize(("changes", "moves", "code", "step"), BROKEN)
def test_each_rule_broken_once(changes, moves, code, step):
    for scoring in (Scoring.STRICT, Scoring.PAPER):
        verdict = TASK.check(small(**changes), answer(moves), scoring)
        assert (verdict.valid, verdict.code, verdict.step) == (False, code, step), verdict.message


def test_good_plan_breaks_nothing_on_the_changed_instances():
    # The instance changes above break only the rule they are listed for: with the plan fitted they pass.
    assert TASK.check(small(t_max=4.0), answer(GOOD[:2])).code == "off_shape"
    assert TASK.check(small(**moved_start("red_2", [0.4, 0.7])), answer([GOOD[1], GOOD[0], *GOOD[2:]])).valid


def _spell(x: float, rng: random.Random) -> str:
    """One of the number spellings JSON allows for x."""
    return rng.choice([repr(x), f"{x:.6f}", f"{x:.4e}", f"{x * 10:.5f}e-1"])


def _text(moves: list[dict], rng: random.Random, jitter: float) -> str:
    items = []
    for m in moves:
        a = rng.uniform(0, 2 * math.pi)
        r = jitter * math.sqrt(rng.random())
        x, y = m["place"][0] + r * math.cos(a), m["place"][1] + r * math.sin(a)
        items.append(f'{{"box": "{m["box"]}", "place": [{_spell(x, rng)}, {_spell(y, rng)}]}}')
    return "<<<[" + ", ".join(items) + "]>>>"


def test_every_spelling_read_keeps_the_verdict_and_the_cost():
    # Canonical reading: a place within the tolerance of a grid point is that point, whatever its digits.
    rng = random.Random(11)
    cases = [({}, GOOD, "ok", None)] + [c for c in BROKEN if c[2] != "off_grid"]
    for changes, moves, code, step in cases:
        inst = small(**changes)
        canonical = TASK.check(inst, answer(moves))
        assert canonical.code == code
        for _ in range(15):
            verdict = TASK.check(inst, _text(moves, rng, 0.9 * inst.on_shape_tolerance))
            assert (verdict.code, verdict.step) == (code, step)
            assert verdict.metrics.get("cost") == canonical.metrics.get("cost")


def test_a_place_beyond_the_tolerance_is_off_grid():
    rng = random.Random(5)
    for _ in range(10):
        moves = with_move(0, place=at_angle(45, 0.12 + rng.uniform(1.05, 3.0) * 0.004))
        assert TASK.check(small(), answer(moves)).code == "off_grid"


def test_footprint_contact_rules():
    assert not shape_plan.overlaps((0.0, 0.0), (0.04, 0.0), 0.04)  # edges touching
    assert shape_plan.overlaps((0.0, 0.0), (0.039, 0.039), 0.04)
    scene = scene_of(small())
    assert shape_plan.touches_bowl(scene, (0.8, 0.73)) == 0  # edge exactly on the rim touches
    assert shape_plan.touches_bowl(scene, (0.8, 0.7301)) == 0
    assert shape_plan.touches_bowl(scene, (0.8, 0.7299)) is None


def test_paper_scoring_equals_strict():
    for moves in (GOOD, GOOD[:-1], with_move(0, place=at_angle(0)), with_move(1, place=at_angle(117))):
        strict = TASK.check(small(), answer(moves), Scoring.STRICT)
        paper = TASK.check(small(), answer(moves), Scoring.PAPER)
        assert strict.model_dump() == paper.model_dump()


@pytest.mark.parametrize(("text", "code"), [
    ("", "malformed"),
    ("I would move the red boxes first.", "malformed"),
    ('[{"box": "red_1", "place": [0.4', "malformed"),
    ('{"box": "red_1"}', "malformed"),
    ('[{"box": 1, "place": [0.42, 0.6]}]', "wrong_type"),
    ('["red_1"]', "wrong_type"),
    ('[{"box": "red_1", "place": [0.42]}]', "wrong_type"),
    ('[{"box": "red_1", "place": ["a", 0.6]}]', "wrong_type"),
    ('[{"box": "red_1", "place": [true, 0.6]}]', "wrong_type"),
    ('[{"box": "red_1", "place": [NaN, 0.6]}]', "wrong_type"),
    ('[{"box": "red_1", "box": "red_2", "place": [0.42, 0.6]}]', "duplicate_key"),
    ('[{"box": "red_9", "place": [0.42, 0.6]}]', "unknown_box"),
    ('[{"box": "red_1", "place": [-1, -1]}]', "off_grid"),
    ("[]", "off_shape"),
])
def test_malformed_answers_give_invalid_verdicts(text, code):
    verdict = TASK.check(small(), text)
    assert (verdict.valid, verdict.code) == (False, code), verdict.message


def test_parser_tolerates_llm_formatting():
    body = json.dumps(GOOD)
    texts = [f"Plan:\n```json\n{body}\n```\nDone.", f"<<<{body}>>> hope this helps",
             "<<<" + body.replace('"', "'") + ">>>", "<<<" + json.dumps({"moves": GOOD}) + ">>>"]
    for text in texts:
        assert TASK.check(small(), text).valid, text


def card_checks(inst: ShapeFormationInstance, moves: list[dict]) -> bool:
    """The task card's layout checks as an outside checker reads them from the instance's fields: each
    place within `on_shape_tolerance` of its shape's outline, each gap along it over the even gap
    within `spacing_band`."""
    for shape in inst.shapes:
        outline = outline_of(shape)
        places = [m["place"] for m in moves if inst.boxes[m["box"]].color == shape.color]
        if any(outline.distance(tuple(p)) > inst.on_shape_tolerance + 1e-9 for p in places):
            return False
        even = outline.even_gap(len(places))
        lo, hi = inst.spacing_band
        if not all(lo <= g / even <= hi for g in outline.gaps([outline.project(tuple(p)) for p in places])):
            return False
    return True


def test_every_plan_the_validator_accepts_passes_the_task_cards_checks(frozen):
    # Outside checkers written from the task card read `spacing_band`; the grid rule must imply it,
    # so no plan this validator accepts (references, and places moved within the tolerance) fails there.
    rng = random.Random(5)
    for inst in frozen:
        moves = json.loads(inst.reference.answer)
        assert card_checks(inst, moves), inst.id
        jittered = []
        for m in moves:
            a, r = rng.uniform(0, 2 * math.pi), inst.on_shape_tolerance * 0.999
            jittered.append({**m, "place": [m["place"][0] + r * math.cos(a), m["place"][1] + r * math.sin(a)]})
        if TASK.check(inst, answer(jittered)).valid:
            assert card_checks(inst, jittered), inst.id


def test_prompt_example_parses_and_names_everything(frozen):
    inst = frozen[-1]
    text = TASK.prompt(inst)
    example = next(line for line in text.splitlines() if line.startswith("<<<[")).replace(", ...", "")
    assert isinstance(TASK.parse(example), ShapeFormationPlan)
    assert all(name in text for name in (*inst.boxes, *inst.bowls)) and "<<<" in text


def test_frozen_references_are_valid_with_true_bounds(frozen):
    assert len(frozen) == 140
    for inst in frozen:
        ref = inst.reference
        for scoring in (Scoring.STRICT, Scoring.PAPER):
            verdict = TASK.check(inst, ref.answer, scoring)
            assert verdict.valid, (inst.id, verdict.message)
            assert verdict.metrics["cost"] == pytest.approx(ref.cost)
        assert shape_plan.lower_bound(scene_of(inst), 0.0) - 1e-6 <= ref.lower_bound <= ref.cost
        assert ref.proven == (ref.lower_bound == ref.cost)
        assert ref.cost <= inst.t_max


def test_tiers_1_to_3_are_proven_and_the_others_close(frozen):
    assert all(i.reference.proven for i in frozen if i.tier <= 3)
    for tier in range(4, 8):
        gaps = [i.reference.cost / i.reference.lower_bound for i in frozen if i.tier == tier]
        assert statistics.median(gaps) <= 1.10, tier


def test_the_time_limit_binds_from_tier_3(frozen):
    # T fits the reference with a margin and a plan 25% slower than the reference breaks it.
    for inst in frozen:
        if inst.tier >= 3:
            assert 1.15 * inst.reference.cost <= inst.t_max <= 1.25 * inst.reference.cost, inst.id


def _brute_force(inst) -> float:
    """The least total time over every phase, assignment and order (small instances only)."""
    grids = grids_of(inst)
    names = list(inst.boxes)
    shape_of = {s.color: i for i, s in enumerate(inst.shapes)}
    best = math.inf
    for phases in itertools.product(*[range(len(g)) for g in grids]):
        choices = [itertools.permutations(grids[i][j]) for i, j in enumerate(phases)]
        for points in itertools.product(*choices):
            place, used = {}, [0] * len(grids)
            for n in names:
                i = shape_of[inst.boxes[n].color]
                place[n] = points[i][used[i]]
                used[i] += 1
            for order in itertools.permutations(names):
                moves = [{"box": n, "place": list(place[n])} for n in order]
                verdict = TASK.check(inst, json.dumps(moves))
                if verdict.valid:
                    best = min(best, verdict.metrics["cost"])
    return best


def test_the_exact_planner_matches_brute_force():
    boxes = {"red_1": {"color": "red", "position": [0.1, 0.1]}, "red_2": {"color": "red", "position": [0.5, 0.3]},
             "red_3": {"color": "red", "position": [0.37, 0.714]},  # under phase 1's 60-degree point
             "blue_1": {"color": "blue", "position": [0.95, 0.6]}}
    inst = small(boxes=boxes, shapes=[SMALL["shapes"][0], {"type": "line", "color": "blue", "start": [0.6, 0.4],
                                                            "end": [0.8, 0.4]}], phases=3)
    ref = TASK.solve(inst)
    assert ref.proven and ref.cost == pytest.approx(_brute_force(inst), abs=1e-6)
    assert TASK.check(inst, ref.answer).metrics["cost"] == ref.cost


def test_regeneration_reproduces_frozen_files(frozen):
    # A sample (the first instance of tiers 1, 4 and 7; `python -m csp.tasks generate shape_formation
    # --check` does all 140): each instance is redrawn from its seed, reference-derived time limit included.
    spec = load_spec("shape_formation")
    for inst in (frozen[0], frozen[60], frozen[120]):
        fresh = TASK.generate(spec, inst.tier, inst.seed, inst.id)
        assert fresh.model_dump(exclude={"reference"}) == inst.model_dump(exclude={"reference"})


def test_generator_deterministic_distinct_and_follows_tiers(frozen):
    spec = load_spec("shape_formation")
    a = TASK.generate(spec, 1, 12345, "x")
    b = TASK.generate(spec, 1, 12345, "x")
    assert a == b
    assert len({i.content_key() for i in frozen}) == len(frozen)
    kinds = {"circle": ("circle", 0), "triangle": ("polygon", 3), "square": ("polygon", 4), "line": ("line", 0)}
    for inst in frozen:
        tier = spec.tier_params(inst.tier, ShapeFormationTier)
        assert [(s.type, len(getattr(s, "vertices", []))) for s in inst.shapes] == [kinds[k] for k in tier.shapes]
        counts = [sum(b.color == s.color for b in inst.boxes.values()) for s in inst.shapes]
        assert counts == tier.boxes and len(inst.bowls) == tier.bowls
        if tier.t_factor is None:
            assert inst.t_max == tier.t_max
        else:
            assert math.ceil(inst.reference.cost * tier.t_factor * 10 - 1e-9) / 10 == inst.t_max
        assert len({s.color for s in inst.shapes}) == len(inst.shapes)
    assert sum(len(i.boxes) for i in frozen if i.tier == 7) > sum(len(i.boxes) for i in frozen if i.tier == 1)


def test_start_layouts_are_legal(frozen):
    for inst in frozen:
        scene = scene_of(inst)
        starts = [b.position for b in inst.boxes.values()]
        assert all(shape_plan.on_table(scene, p) and shape_plan.touches_bowl(scene, p) is None for p in starts)
        assert not any(shape_plan.overlaps(p, q, inst.box_size) for i, p in enumerate(starts) for q in starts[i + 1:])


def _replay(inst, order_of_places):
    state = TASK.initial_state(inst)
    steps = []
    for box, place in order_of_places:
        match = [a for a in TASK.legal_actions(inst, state)
                 if a.data["box"] == box and math.dist(a.data["place"], place) <= inst.on_shape_tolerance]
        assert len(match) == 1, (inst.id, box)
        state = TASK.apply_step(inst, state, match)
        steps.append(match)
    return state, steps


def test_incremental_interface_replays_the_reference(frozen):
    for inst in frozen[::20]:
        moves = json.loads(inst.reference.answer)
        state, steps = _replay(inst, [(m["box"], m["place"]) for m in moves])
        assert TASK.is_goal(inst, state) and TASK.distance_to_goal(inst, state) == 0
        assert pickle.loads(pickle.dumps(state)) == state
        verdict = TASK.check(inst, TASK.assemble(inst, steps))
        assert verdict.valid and verdict.metrics["cost"] == pytest.approx(inst.reference.cost)
        # The library's points are the grid points rounded to 0.1 mm: the state's clock is that close.
        assert state.time == pytest.approx(inst.reference.cost, abs=1e-3)
        with pytest.raises(IllegalAction) as err:
            TASK.apply_step(inst, state, [steps[0][0]])
        assert err.value.code == "box_moved_twice"
        assert "still to move: none" in TASK.describe_state(inst, state)


def test_random_stepwise_plans_respect_the_bound(frozen):
    rng = random.Random(3)
    for inst in frozen[::10]:
        state, steps = TASK.initial_state(inst), []
        start_gap = TASK.distance_to_goal(inst, state)
        while not TASK.is_goal(inst, state):
            actions = TASK.legal_actions(inst, state)
            if not actions:
                break
            pick = rng.choice(actions)
            state = TASK.apply_step(inst, state, [pick])
            steps.append([pick])
        assert start_gap > 0
        if TASK.is_goal(inst, state):
            verdict = TASK.check(inst, TASK.assemble(inst, steps))
            assert verdict.valid and verdict.metrics["cost"] >= inst.reference.lower_bound


def test_drawer_renders_plans_and_violations(tmp_path, frozen):
    from csp.report.render import render
    from csp.tasks.shape_formation.drawing import _positions_at, duration

    inst = frozen[-1]
    plan = TASK.parse(inst.reference.answer)
    assert duration(inst, plan) == pytest.approx(inst.reference.cost)
    where, _grip = _positions_at(inst, plan.moves, 0.0)
    assert where == {n: b.position for n, b in inst.boxes.items()}
    moves = json.loads(inst.reference.answer)
    moves[1]["place"] = moves[0]["place"]
    for text, name in ((inst.reference.answer, "ok.png"), (json.dumps(moves), "bad.png")):
        out = render("shape_formation", inst, text, tmp_path / name)
        assert out.stat().st_size > 1000


def test_a_tier_with_both_or_neither_time_limit_rule_is_refused_when_the_spec_loads(tmp_path):
    data = yaml.safe_load(spec_path("shape_formation").read_text())
    third = {k: v for k, v in data["tiers"][2].items() if k not in ("t_max", "t_factor")}
    for tier in ({**third, "t_max": 25, "t_factor": 1.5}, third):
        path = tmp_path / "shape_formation.yaml"
        path.write_text(yaml.safe_dump({**data, "tiers": [tier]}))
        with pytest.raises(SpecError, match="task shape_formation tier 1: needs exactly one of t_max and t_factor"):
            load_spec("shape_formation", path)
