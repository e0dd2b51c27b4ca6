"""Behaviour of the BoxNet-3D task over its region graph: generator, parser, validator, reference, frozen set."""

from __future__ import annotations

from collections import deque

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from csp.tasks.base import IllegalAction, ParseError, Scoring, get_task
from csp.tasks.boxnet3d.models import DONE, OFF, Boxnet3dInstance, TableArm, TableBowl, TableBox, ZoneSpec
from csp.tasks.boxnet3d.prompt import problem_from_text
from csp.tasks.boxnet3d.rules import problem_of
from csp.tasks.boxnet3d.sim import layout
from csp.tasks.boxnet3d.solver import solve_text
from csp.tasks.store import generate_instances, load_instances, load_spec

TASK = get_task("boxnet3d")
BOTH = (Scoring.STRICT, Scoring.PAPER)


def make(boxes: dict[str, tuple[str, list[float]]], bowls: dict[str, list[float]], n_arms: int = 3,
         capacity: int = 4) -> Boxnet3dInstance:
    zones = layout.zones(n_arms)
    arms = {a: TableArm(base=b, reach=[z for z, s in zones.items() if a in s["arms"]])
            for a, b in layout.arm_bases(n_arms).items()}
    return Boxnet3dInstance(
        id="x", tier=1, seed=0, arms=arms,
        zones={z: ZoneSpec(kind=s["kind"], rect=s["rect"]) for z, s in zones.items()},
        boxes={n: TableBox(color=c, position=xy) for n, (c, xy) in boxes.items()},
        bowls={f"bowl_{c}": TableBowl(color=c, center=xy, radius=layout.BOWL_RADIUS) for c, xy in bowls.items()},
        box_size=layout.BOX_SIZE, border_capacity=capacity,
    )


# 3 arms: region_1 [0, .4], border_1_2 [.4, .5], region_2 [.5, .85], border_2_3 [.85, .95], region_3 [.95, 1.35]
SMALL = make({"box_red": ("red", [0.2, 0.1]), "box_blue": ("blue", [0.45, 0.0]), "box_green": ("green", [1.1, 0.0])},
             {"red": [1.15, 0.15], "blue": [0.7, 0.15], "green": [1.25, 0.2]})
SOLUTION = """pick_place(arm_2, box_blue, bowl_blue)
pick_place(arm_1, box_red, border_1_2)
pick_place(arm_2, box_red, border_2_3)
pick_place(arm_3, box_red, bowl_red)
pick_place(arm_3, box_green, bowl_green)"""


def verdict(answer: str, scoring: Scoring = Scoring.STRICT, inst: Boxnet3dInstance = SMALL):
    return TASK.check(inst, answer, scoring)


def test_zones_from_positions():
    assert problem_of(SMALL).start == {"box_red": "region_1", "box_blue": "border_1_2", "box_green": "region_3"}
    assert problem_of(SMALL).bowl_zone == {"bowl_red": "region_3", "bowl_blue": "region_2", "bowl_green": "region_3"}
    inside = SMALL.model_copy(update={"boxes": {**SMALL.boxes, "box_red": TableBox(color="red", position=[1.16, 0.14])}})
    assert problem_of(inside).start["box_red"] == DONE


@pytest.mark.parametrize("scoring", BOTH)
def test_solution_is_valid_with_its_cost(scoring):
    v = verdict(SOLUTION, scoring)
    assert v.valid and v.code == "ok" and v.metrics["cost"] == 5


def test_reference_is_optimal_on_the_small_scene():
    ref = TASK.solve(SMALL)
    assert ref.cost == ref.lower_bound == 5 and ref.proven
    assert verdict(ref.answer).valid


@pytest.mark.parametrize(
    ("answer", "code", "step", "inst"),
    [
        ("pick_place(arm_9, box_blue, bowl_blue)", "unknown_arm", 0, SMALL),
        ("pick_place(arm_2, box_pink, bowl_blue)", "unknown_box", 0, SMALL),
        ("pick_place(arm_2, box_blue, bowl_pink)", "unknown_destination", 0, SMALL),
        ("pick_place(arm_2, box_blue, region_2)", "not_a_destination", 0, SMALL),
        ("pick_place(arm_2, box_blue, bowl_blue)\npick_place(arm_2, box_blue, bowl_blue)", "box_already_in_bowl", 1, SMALL),
        ("pick_place(arm_2, box_red, border_1_2)", "box_out_of_reach", 0, SMALL),
        ("pick_place(arm_1, box_red, border_2_3)", "destination_out_of_reach", 0, SMALL),
        ("pick_place(arm_1, box_blue, bowl_blue)", "destination_out_of_reach", 0, SMALL),
        ("pick_place(arm_2, box_blue, bowl_red)", "wrong_bowl", 0, SMALL),
        ("pick_place(arm_1, box_blue, border_1_2)", "no_move", 0, SMALL),
        ("pick_place(arm_1, box_red, border_1_2)", "border_full", 0, SMALL.model_copy(update={"border_capacity": 1})),
        ("pick_place(arm_2, box_blue, bowl_blue)", "goal_not_reached", None, SMALL),
        ("pick_place(arm_1, box_red, border_1_2)", "box_unreachable", 0,
         SMALL.model_copy(update={"boxes": {**SMALL.boxes, "box_red": TableBox(color="red", position=[-3.0, 0.0])}})),
    ],
)
def test_each_rule_has_its_code(answer, code, step, inst):
    v = verdict(answer, Scoring.STRICT, inst)
    assert not v.valid and v.code == code and v.step == step
    assert v.message


def test_refusal_reason_names_arm_and_zone():
    v = verdict("pick_place(arm_2, box_red, border_1_2)")
    assert "arm_2" in v.message and "region_1" in v.message and "step 0" in v.message


def test_paper_scoring_skips_illegal_actions():
    lenient = "pick_place(arm_2, box_red, border_1_2)\n" + SOLUTION + "\npick_place(arm_3, box_red, bowl_red)"
    assert not verdict(lenient, Scoring.STRICT).valid
    v = verdict(lenient, Scoring.PAPER)
    assert v.valid and v.metrics["cost"] == 5
    assert verdict("pick_place(arm_2, box_red, border_1_2)", Scoring.PAPER).code == "goal_not_reached"


@pytest.mark.parametrize(
    "answer",
    [
        '[["arm_2", "box_blue", "bowl_blue"], ["arm_1", "box_red", "border_1_2"], ["arm_2", "box_red", "border_2_3"],'
        ' ["arm_3", "box_red", "bowl_red"], ["arm_3", "box_green", "bowl_green"]]',
        "```json\n" + str([{"arm": a, "box": b, "destination": d} for a, b, d in [
            ("arm_2", "box_blue", "bowl_blue"), ("arm_1", "box_red", "border_1_2"), ("arm_2", "box_red", "border_2_3"),
            ("arm_3", "box_red", "bowl_red"), ("arm_3", "box_green", "bowl_green")]]) + "\n```",
        "Thinking...\n<<<\n" + SOLUTION.replace("arm_2,", "'arm_2',") + "\n>>>\nDone.",
    ],
)
def test_other_answer_forms_parse(answer):
    assert verdict(answer).valid


_NAME_SPELLINGS = [str, str.upper, lambda n: f"'{n}'", lambda n: "".join(chr(ord(c) + 0xFEE0) if c.isalnum() else c
                                                                          for c in n)]


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["arm_1", "arm_2", "arm_3", "arm_9"]),
                          st.sampled_from(["box_red", "box_blue", "box_green"]),
                          st.sampled_from(["bowl_red", "bowl_blue", "bowl_green", "border_1_2", "border_2_3", "region_1"])),
                min_size=1, max_size=5), st.data())
def test_every_spelling_read_gives_the_canonical_verdict(actions, data):
    canonical = "\n".join(f"pick_place({a}, {b}, {d})" for a, b, d in actions)
    respelt = "\n".join("pick_place(" + ", ".join(data.draw(st.sampled_from(_NAME_SPELLINGS))(n) for n in act) + ")"
                         for act in actions)
    want, got = verdict(canonical), verdict(respelt)
    assert (got.valid, got.code, got.step, got.metrics.get("cost")) == (want.valid, want.code, want.step,
                                                                         want.metrics.get("cost"))


@pytest.mark.parametrize(
    ("answer", "code"),
    [
        ("", "malformed"),
        ("I would move the red box first.", "malformed"),
        ("[[", "malformed"),
        ('[{"arm": 1, "box": "box_red", "destination": "bowl_red"}]', "malformed"),
        ('[["arm_1", "box_red"]]', "malformed"),
        ('{"actions": "pick"}', "malformed"),
        ('{"actions": [["arm_2", "box_blue", "bowl_blue"]], "actions": []}', "duplicate_key"),
        ("{'actions': [['arm_2', 'box_blue', 'bowl_blue']], 'actions': []}", "duplicate_key"),
        ('[{"arm": "arm_2", "arm": "arm_1", "box": "box_blue", "destination": "bowl_blue"}]', "duplicate_key"),
        ("<<<" + "[" * 3000 + ">>>", "malformed"),
        ("<<<[\x00]>>>", "malformed"),
        ("<<<[\udcff, \x1b[0m]>>>", "malformed"),
        ("x" * 2_000_000, "malformed"),
        ("pick_place(arm_-1, box_red, border_1_2)", "unknown_arm"),
        ("pick_place(arm_1, box_red, border_0_1)", "unknown_destination"),
    ],
)
def test_malformed_answers_are_verdicts(answer, code):
    v = verdict(answer)
    assert not v.valid and v.code == code


@settings(max_examples=60, deadline=None)
@given(st.text(max_size=200))
def test_parser_and_validator_never_raise(text):
    for scoring in BOTH:
        assert verdict(text, scoring).code != "validator_error"


def test_prompt_example_parses_and_prompt_round_trips():
    text = TASK.prompt(SMALL)
    example = text.split("complete answer for that box:\n", 1)[1].split("\nWrap", 1)[0]
    plan = TASK.parse(example)
    assert not isinstance(plan, ParseError) and len(plan.actions) == 2
    back = problem_from_text(text)
    p = problem_of(SMALL)
    assert (back.reach, back.start, back.bowl_zone, back.box_color, back.capacity) == (
        p.reach, p.start, p.bowl_zone, p.box_color, p.capacity)
    assert verdict(solve_text(text)).valid
    assert "<<<" in text and ">>>" in text


def test_prompt_states_done_and_lost_boxes():
    boxes = {**SMALL.boxes, "box_red": TableBox(color="red", position=[1.15, 0.15]),
             "box_green": TableBox(color="green", position=[-3.0, 0.0])}
    text = TASK.prompt(SMALL.model_copy(update={"boxes": boxes}))
    assert "box_red (red) in bowl_red (done)" in text and "box_green (green) outside every zone" in text
    assert problem_from_text(text).start == {"box_red": DONE, "box_blue": "border_1_2", "box_green": OFF}
    with pytest.raises(ValueError, match="outside every zone"):
        solve_text(text)


def test_incremental_interface():
    s = TASK.initial_state(SMALL)
    texts = [a.text for a in TASK.legal_actions(SMALL, s)]
    assert "pick_place(arm_2, box_blue, bowl_blue)" in texts and "pick_place(arm_2, box_red, border_1_2)" not in texts
    with pytest.raises(IllegalAction) as err:
        TASK.apply_step(SMALL, s, [next(a for a in TASK.legal_actions(SMALL, s) if a.robot == "arm_1").model_copy(
            update={"data": {"arm": "arm_2", "box": "box_red", "destination": "border_1_2"}})])
    assert err.value.code == "box_out_of_reach"
    plan = TASK.parse(SOLUTION)
    assert TASK.distance_to_goal(SMALL, s) == 5
    steps = []
    for act in plan.actions:
        chosen = next(a for a in TASK.legal_actions(SMALL, s) if a.text == act.text())
        s = TASK.apply_step(SMALL, s, [chosen])
        steps.append([chosen])
    assert TASK.is_goal(SMALL, s) and TASK.distance_to_goal(SMALL, s) == 0
    assert verdict(TASK.assemble(SMALL, steps)).valid


def bfs_optimum(inst: Boxnet3dInstance) -> int:
    """Fewest actions by breadth-first search over whole placements (no per-box argument)."""
    start = TASK.initial_state(inst)
    seen, queue = {start}, deque([(start, 0)])
    while queue:
        s, d = queue.popleft()
        if TASK.is_goal(inst, s):
            return d
        for a in TASK.legal_actions(inst, s):
            n = TASK.apply_step(inst, s, [a])
            if n not in seen:
                seen.add(n)
                queue.append((n, d + 1))
    raise AssertionError("unsolvable")


# -- the frozen set ---------------------------------------------------------------------------
FROZEN = load_instances("boxnet3d")
SPEC = load_spec("boxnet3d")


def test_frozen_set_size_and_tiers():
    assert len(FROZEN) == 60
    for inst in FROZEN:
        tier = SPEC.tiers[inst.tier - 1]
        assert len(inst.arms) == tier.arms and len(inst.boxes) == tier.boxes == len(inst.bowls)
        p = problem_of(inst)
        assert all(z not in (DONE, OFF) for z in p.start.values())
        for border in (z for z, k in p.zone_kind.items() if k == "border"):
            assert sum(z == border for z in p.start.values()) <= inst.border_capacity - 2
    assert len({i.content_key() for i in FROZEN}) == len(FROZEN)


@pytest.mark.parametrize("inst", FROZEN, ids=lambda i: i.id)
def test_frozen_reference_valid_and_proven(inst):
    for scoring in BOTH:
        v = TASK.check(inst, inst.reference.answer, scoring)
        assert v.valid and v.metrics["cost"] == inst.reference.cost
    assert inst.reference.proven and inst.reference.cost == inst.reference.lower_bound


@pytest.mark.parametrize("inst", [i for i in FROZEN if i.tier == 1] + [i for i in FROZEN if i.tier == 2][:4],
                         ids=lambda i: i.id)
def test_reference_matches_exhaustive_search(inst):
    assert bfs_optimum(inst) == inst.reference.cost


def test_regeneration_matches_frozen_files_and_is_deterministic():
    fresh = list(generate_instances(TASK, SPEC))
    strip = {"reference"}
    assert [i.model_dump(exclude=strip) for i in fresh] == [i.model_dump(exclude=strip) for i in FROZEN]
    again = TASK.generate(SPEC, 3, FROZEN[-1].seed, FROZEN[-1].id)
    assert again.model_dump(exclude=strip) == FROZEN[-1].model_dump(exclude=strip)


def test_train_split_differs_from_test():
    train = list(generate_instances(TASK, SPEC, "train"))
    assert len(train) == 3 * SPEC.splits["train"].per_tier
    assert not {i.content_key() for i in train} & {i.content_key() for i in FROZEN}


def test_drawing_follows_the_plan(tmp_path):
    from csp.report.render import render
    from csp.tasks.boxnet3d.drawing import positions_at

    plan = TASK.parse(SOLUTION)
    pos, stopped = positions_at(SMALL, plan, None)
    assert stopped is None and pos["box_red"] == SMALL.bowls["bowl_red"].center
    pos, _ = positions_at(SMALL, plan, 2.0)  # after two actions box_red waits on border_1_2
    assert problem_of(SMALL.model_copy(update={"boxes": {
        n: TableBox(color=b.color, position=pos[n]) for n, b in SMALL.boxes.items()}})).start["box_red"] == "border_1_2"
    _, stopped = positions_at(SMALL, TASK.parse("pick_place(arm_2, box_blue, bowl_blue)\n"
                                                "pick_place(arm_2, box_red, border_1_2)"), None)
    assert stopped == 1
    assert render("boxnet3d", FROZEN[0], FROZEN[0].reference.answer, tmp_path / "a.png").stat().st_size > 1000
