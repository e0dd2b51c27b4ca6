"""Shape Formation: one answer per validator rule, malformed text, frozen references, regeneration,
the incremental interface and the drawer."""

from __future__ import annotations

import json
import math
import pickle
import random

import pytest

from csp.solvers import shape_plan
from csp.tasks.base import IllegalAction, Scoring, get_task
from csp.tasks.shape_formation import ShapeFormationInstance, ShapeFormationPlan, scene_of
from csp.tasks.store import generate_instances, load_instances, load_spec

TASK = get_task("shape_formation")

# A hand-made table: a red circle of 4 boxes (slots at 0, 90, 180, 270 degrees), a blue line of 3.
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
    "t_max": 25.0, "on_shape_tolerance": 0.01, "spacing_band": [0.8, 1.2],
}
GOOD = [
    {"box": "red_1", "place": [0.42, 0.6]}, {"box": "red_2", "place": [0.3, 0.72]},
    {"box": "red_3", "place": [0.18, 0.6]}, {"box": "red_4", "place": [0.3, 0.48]},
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


def at_angle(deg: float) -> list[float]:
    a = math.radians(deg)
    return [0.3 + 0.12 * math.cos(a), 0.6 + 0.12 * math.sin(a)]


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


@pytest.mark.parametrize(("moves", "code", "step"), [
    (GOOD + [{"box": "purple_1", "place": [0.5, 0.9]}], "unknown_box", 7),
    (GOOD + [{"box": "red_1", "place": [0.42, 0.6]}], "box_moved_twice", 7),
    (with_move(0, place=[-0.1, 0.5]), "off_table", 0),
    (with_move(0, place=[0.99, 0.5]), "off_table", 0),  # centre on the table, footprint not
    (with_move(0, place=[0.8, 0.74]), "on_bowl", 0),
    (with_move(0, place=[0.21, 0.11]), "overlap", 0),  # onto red_2, which has not moved yet
    (with_move(1, place=[0.43, 0.61]), "overlap", 1),  # onto red_1, already placed
    (with_move(0, place=[0.44, 0.6]), "off_shape", 0),
    (GOOD[:-1], "off_shape", None),  # blue_3 never moved
    (with_move(0, place=at_angle(25)), "uneven_spacing", None),
    (with_move(5, place=[0.70, 0.4]), "uneven_spacing", None),  # the line's middle box off centre
])
def test_each_rule_broken_once(moves, code, step):
    for scoring in (Scoring.STRICT, Scoring.PAPER):
        verdict = TASK.check(small(), answer(moves), scoring)
        assert (verdict.valid, verdict.code, verdict.step) == (False, code, step), verdict.message


def test_over_time():
    verdict = TASK.check(small(t_max=4.0), answer(GOOD))
    assert (verdict.code, verdict.valid) == ("over_time", False)
    assert 0 < verdict.step < len(GOOD)


def test_within_tolerances_is_valid():
    # 8 mm off the outline and a gap 1.1 times the even gap are both allowed.
    moves = with_move(0, place=[0.428, 0.6])
    moves = [*moves[:5], {"box": "blue_2", "place": [0.765, 0.4]}, moves[6]]
    assert TASK.check(small(), answer(moves)).valid


def test_footprint_contact_rules():
    assert not shape_plan.overlaps((0.0, 0.0), (0.04, 0.0), 0.04)  # edges touching
    assert shape_plan.overlaps((0.0, 0.0), (0.039, 0.039), 0.04)
    scene = scene_of(small())
    assert shape_plan.touches_bowl(scene, (0.8, 0.73)) == 0  # edge exactly on the rim touches
    assert shape_plan.touches_bowl(scene, (0.8, 0.7301)) == 0
    assert shape_plan.touches_bowl(scene, (0.8, 0.7299)) is None


def test_paper_scoring_equals_strict():
    for moves in (GOOD, GOOD[:-1], with_move(0, place=[0.8, 0.74]), with_move(0, place=at_angle(25))):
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
    ('[{"box": "red_1", "place": [-1, -1]}]', "off_table"),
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
        assert ref.lower_bound <= ref.cost
        assert ref.lower_bound == pytest.approx(shape_plan.lower_bound(scene_of(inst), inst.on_shape_tolerance),
                                                abs=1e-6)
        assert ref.cost <= inst.t_max


def test_regeneration_reproduces_frozen_files(frozen):
    spec = load_spec("shape_formation")
    fresh = list(generate_instances(TASK, spec))
    assert [i.model_dump(exclude={"reference"}) for i in fresh] == [i.model_dump(exclude={"reference"}) for i in frozen]


def test_generator_deterministic_distinct_and_follows_tiers(frozen):
    spec = load_spec("shape_formation")
    a = TASK.generate(spec, 3, 12345, "x")
    b = TASK.generate(spec, 3, 12345, "x")
    assert a == b
    assert len({i.content_key() for i in frozen}) == len(frozen)
    kinds = {"circle": ("circle", 0), "triangle": ("polygon", 3), "square": ("polygon", 4), "line": ("line", 0)}
    for inst in frozen:
        tier = spec.tiers[inst.tier - 1]
        assert [(s.type, len(getattr(s, "vertices", []))) for s in inst.shapes] == [kinds[k] for k in tier["shapes"]]
        counts = [sum(b.color == s.color for b in inst.boxes.values()) for s in inst.shapes]
        assert counts == tier["boxes"] and len(inst.bowls) == tier["bowls"] and inst.t_max == tier["t_max"]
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
                 if a.data["box"] == box and math.dist(a.data["place"], place) < 1e-9]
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
        assert state.time == pytest.approx(inst.reference.cost)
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
    from csp.viz import render
    from csp.viz.shape_formation import _positions_at, duration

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
