"""BoxLift: generator, prompt, parser, validator codes under both scorings, solver and frozen instances."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from csp.tasks import store
from csp.tasks.base import IllegalAction, ParseError, RejectedInstance, Scoring, get_task
from csp.tasks.boxlift.bounds import aggregate, lower_bound
from csp.tasks.boxlift.colgen import config_bound, dive
from csp.tasks.boxlift.cpsat import feasible_in, solve_boxlift
from csp.tasks.boxlift.greedy import first_fit_plan, greedy_estimate, greedy_plan
from csp.tasks.boxlift.models import BoxLiftInstance, BoxLiftTier

TASK = get_task("boxlift")
SPEC = store.load_spec("boxlift")


def make(boxes: list[int], lifters: list[int], budget: int | None = None) -> BoxLiftInstance:
    return BoxLiftInstance(
        task="boxlift",
        id="x",
        tier=1,
        seed=0,
        boxes=boxes,
        lifters=lifters,
        step_budget=greedy_estimate(boxes, lifters) if budget is None else budget,
    )


# boxes 50, 40, 30, 20, 20 with lifters 30, 25, 20, 40: the prompt's example, two steps.
SMALL = make([50, 40, 30, 20, 20], [30, 25, 20, 40], budget=3)
GOOD = "Step 1: [(50, [0, 1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0]), (20, [1])]"


def check(text: str, scoring: Scoring = Scoring.STRICT, inst: BoxLiftInstance = SMALL):
    return TASK.check(inst, text, scoring)


# -- the valid answer and its costs ------------------------------------------------------------
def test_good_answer_is_valid_under_both_scorings() -> None:
    for scoring in Scoring:
        verdict = check(GOOD, scoring)
        assert verdict.valid, verdict
        assert verdict.metrics["cost"] == 2


def test_answer_in_fences_with_prose_and_json_lists_parses() -> None:
    text = "Thinking...\n<<<```\nStep 1: [[50, [0, 1]], [40, [3]], [20, [2]]]\nStep 2: [[30, [0]], [20, [1]]]\n```>>>\nDone."
    assert check(text).valid


# -- one test per validator code (strict) ------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "code", "step"),
    [
        ("Step 1: [(55, [0, 1])]\nStep 2: []", "unknown_weight", 0),
        ("Step 1: [(50, [0, 1])]\nStep 2: [(50, [3])]", "box_not_remaining", 1),
        ("Step 1: [(50, [0, 4])]", "bad_lifter_index", 0),
        ("Step 1: [(50, [-1, 0])]", "bad_lifter_index", 0),
        ("Step 1: [(50, [0, 1]), (40, [1])]", "lifter_reused", 0),
        ("Step 1: [(40, [3, 3])]", "lifter_reused", 0),
        ("Step 1: [(50, [1, 2])]", "over_capacity", 0),
        ("Step 1: [(50, [])]", "over_capacity", 0),
        ("Step 1: [(50, [0, 1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0])]", "boxes_left", None),
        ("Step 1: [(50, [0, 1])]\nStep 2: [(40, [3])]\nStep 3: [(30, [0])]\nStep 4: [(20, [1]), (20, [2])]",
         "over_budget", 3),
        ("Step 1: [(50, [0, 1])\nStep 2: [(40, [3])]", "malformed", 0),
    ],
)
def test_each_rule_has_its_code(text: str, code: str, step: int | None) -> None:
    verdict = check(text)
    assert not verdict.valid
    assert verdict.code == code, verdict
    assert verdict.step == step


def test_boxes_left_names_the_boxes() -> None:
    verdict = check("Step 1: [(50, [0, 1]), (40, [3]), (20, [2])]")
    assert verdict.code == "boxes_left"
    assert "[30, 20]" in verdict.message
    assert verdict.metrics["lifted_fraction"] == pytest.approx(3 / 5)


# -- paper leniencies: accepted by paper, rejected by strict ---------------------------------------
@pytest.mark.parametrize(
    ("text", "strict_code", "paper_cost"),
    [
        # an illegal assignment (too weak) is skipped; the box is lifted later
        ("Step 1: [(50, [2]), (40, [3])]\nStep 2: [(50, [0, 1]), (30, [3])]\nStep 3: [(20, [0]), (20, [1])]",
         "over_capacity", 3),
        # an unknown weight and a reused lifter are skipped; a lifter of a skipped assignment stays free
        ("Step 1: [(99, [0]), (50, [0, 1]), (40, [1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0]), (20, [1])]",
         "unknown_weight", 2),
        # steps past the budget are ignored, even unreadable ones
        (GOOD + "\nStep 3: []\nStep 4: [(what, ever)]", "over_budget", 2),
        # an out-of-range index is skipped
        ("Step 1: [(50, [0, 7]), (50, [0, 1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0]), (20, [1])]",
         "bad_lifter_index", 2),
    ],
)
def test_paper_leniencies(text: str, strict_code: str, paper_cost: int) -> None:
    strict = check(text, Scoring.STRICT)
    paper = check(text, Scoring.PAPER)
    assert not strict.valid and strict.code == strict_code
    assert paper.valid, paper
    assert paper.metrics["cost"] == paper_cost


def test_paper_ignores_boxes_lifted_after_the_budget() -> None:
    text = "Step 1: [(50, [0, 1])]\nStep 2: [(40, [3])]\nStep 3: [(30, [0])]\nStep 4: [(20, [1]), (20, [2])]"
    verdict = check(text, Scoring.PAPER)
    assert verdict.code == "boxes_left"


def test_paper_still_fails_unreadable_step_within_budget() -> None:
    assert check("Step 1: [(50, [0, 1])]\nStep 2: (40, [3]) and more", Scoring.PAPER).code == "malformed"


def test_paper_skips_negative_index_and_duplicate_lifter() -> None:
    # The published checker would let index -1 wrap and a doubled lifter count twice; here both are skipped.
    inst = make([60], [40, 30], budget=1)
    for text in ("Step 1: [(60, [-1, 0])]", "Step 1: [(60, [0, 0])]"):
        assert check(text, Scoring.PAPER, inst).code == "boxes_left"
    assert check("Step 1: [(60, [-3, 0])]", Scoring.PAPER, inst).code == "malformed"  # raises there too


# -- malformed answers never raise -------------------------------------------------------------
@pytest.mark.parametrize(
    "text",
    [
        "",
        "I would lift the heavy boxes first.",
        "Step 1: [(50, [0, 1]",
        'Step 1: [("50", [0, 1])]',
        "Step 1: [(50, 0)]",
        "Step 1: [(50, [0.5])]",
        "Step 1: [(True, [0])]",
        "Step 1: [50, 40]",
        "Step 1: {'50': [0, 1]}",
        "Step 1: [(50, [0, 1], 3)]",
        "<<<>>>",
        "Step 1: [(50, ['a'])]",
    ],
)
def test_malformed_answers_are_verdicts(text: str) -> None:
    verdict = check(text)
    assert not verdict.valid and verdict.code == "malformed", verdict
    assert not check(text, Scoring.PAPER).valid


@pytest.mark.parametrize(
    "text",
    [
        "Step 1: [(50, [0, 1]), (40, [3]), (20, [2])],\nStep 2: [(30, [0]), (20, [1])],",
        "**Step 1:** [(50, [0, 1]), (40, [3]), (20, [2])];\n**Step 2:** [(30, [0]), (20, [1])].",
        "- step 1: [(50.0, [0, 1]), (40, [3]), (20, [2])]\n- STEP 2: [(30, [0]), (20.0, [1])]",
        "Costs [1, 1.05] aside:\n<<<" + "Step 1: [(50, [0, 1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0]), (20, [1])]"
        + ">>>\nEach step is wrapped as <<< and >>> asked.",
        "Step １: [(５0, [0, 1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0]), (20, [1])]",
    ],
)
def test_strict_reads_ordinary_llm_formatting(text: str) -> None:
    verdict = check(text)
    assert verdict.valid and verdict.metrics["cost"] == 2, verdict


@pytest.mark.parametrize(
    ("text", "code"),
    [
        (GOOD, "ok"),
        ("<<<" + GOOD + ">>>", "ok"),
        (GOOD.replace("(50,", "(50.0,"), "ok"),  # `==` finds the box of 50
        (GOOD.lower(), "boxes_left"),  # a lowercase `step` is no step
        (GOOD.replace("]\n", "],\n"), "malformed"),  # a tuple of one list of three pairs does not unpack
        ("Step 1: [(50, [0, 1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0]), (20, [-9])]", "malformed"),
        ("Step 1: [(50, [0, 1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0]), (20, [1.0])]", "malformed"),
        ("Step 1: [(50, [0, 1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0]), (20+0, [1])]", "malformed"),
        ("Step 1 [(50, [0, 1])]", "malformed"),
    ],
)
def test_paper_is_the_published_checker_format_included(text: str, code: str) -> None:
    assert check(text, Scoring.PAPER).code == code


@settings(max_examples=100, deadline=None)
@given(st.lists(st.lists(st.tuples(st.sampled_from([50, 40, 30, 20, 99]), st.lists(st.integers(0, 4), max_size=3)),
                         max_size=4), min_size=1, max_size=4), st.data())
def test_every_spelling_read_gives_the_canonical_verdict(steps, data) -> None:
    canonical = "\n".join(f"Step {k}: " + repr(s) for k, s in enumerate(steps, 1))
    lines = []
    for k, s in enumerate(steps, 1):
        label = data.draw(st.sampled_from(["Step {}:", "step {}:", "**Step {}:**", "- STEP {}:"])).format(k)
        pairs = ", ".join(f"({data.draw(st.sampled_from([str(w), f'{w}.0']))}, {ls})" for w, ls in s)
        lines.append(f"{label} [{pairs}]" + data.draw(st.sampled_from(["", ",", ";", "."])))
    want, got = check(canonical), check("\n".join(lines))
    assert (got.valid, got.code, got.step, got.metrics.get("cost")) == (want.valid, want.code, want.step,
                                                                         want.metrics.get("cost"))


@settings(max_examples=150, deadline=None)
@given(st.text(alphabet="Step 0123456789:[](), -'\"<>\n", max_size=80))
def test_arbitrary_text_never_raises(text: str) -> None:
    for scoring in Scoring:
        verdict = check(text, scoring)
        assert verdict.code != "validator_error", verdict


def test_deeply_nested_step_is_malformed() -> None:
    assert check("Step 1: " + "[" * 5000).code == "malformed"


def test_parse_returns_parse_error_without_steps() -> None:
    assert isinstance(TASK.parse("no steps here"), ParseError)


def test_lone_pair_is_one_assignment() -> None:
    inst = make([50], [30, 25], budget=1)
    assert check("Step 1: (50, [0, 1])", inst=inst).valid


def test_format_answer_round_trips() -> None:
    plan = TASK.parse(GOOD)
    assert TASK.format_answer(SMALL, plan) == GOOD


# -- generator ---------------------------------------------------------------------------------
def test_generator_is_deterministic_and_respects_tiers() -> None:
    for tier in range(1, len(SPEC.tiers) + 1):
        params = SPEC.tier_params(tier, BoxLiftTier)
        for seed in (11, 12):
            try:
                a = TASK.generate(SPEC, tier, seed, "a")
            except RejectedInstance:
                continue
            assert a == TASK.generate(SPEC, tier, seed, "a")
            assert len(a.boxes) == params.boxes and len(a.lifters) == params.lifters
            assert all(params.weight[0] <= w <= params.weight[1] for w in a.boxes)
            assert all(params.capacity[0] <= c <= params.capacity[1] for c in a.lifters)
            assert max(a.boxes) <= sum(a.lifters)
            assert a.step_budget == greedy_estimate(a.boxes, a.lifters)


def test_spec_matches_published_tiers() -> None:
    published = [
        (8, 3, 10, 100, 40, 80), (12, 4, 20, 200, 30, 120), (16, 5, 30, 300, 40, 160), (20, 6, 40, 400, 50, 200),
        (24, 6, 40, 400, 50, 200), (8, 4, 10, 100, 40, 80), (12, 5, 20, 200, 30, 120), (16, 6, 30, 300, 40, 160),
        (20, 7, 40, 400, 50, 200), (24, 7, 40, 400, 50, 200), (28, 6, 40, 400, 50, 200), (28, 7, 40, 400, 50, 200),
        (32, 6, 60, 600, 70, 250), (32, 7, 60, 600, 70, 250),
    ]
    tiers = [SPEC.tier_params(k, BoxLiftTier) for k in range(1, len(SPEC.tiers) + 1)]
    got = [(t.boxes, t.lifters, *t.weight, *t.capacity) for t in tiers]
    assert got == published
    assert SPEC.per_tier * len(SPEC.tiers) == 140


def test_generator_rejects_unliftable_draws() -> None:
    spec = SPEC.model_copy(update={"tiers": [BoxLiftTier(boxes=5, lifters=1, weight=(90, 100), capacity=(10, 20))]})
    with pytest.raises(RejectedInstance):
        TASK.generate(spec, 1, 3, "a")


# -- greedy budget and solver ------------------------------------------------------------------
def test_greedy_estimate_follows_the_published_rule() -> None:
    # heaviest first: 90 takes lifters 0,1 (50+45); 60 cannot be carried by lifter 2 (30): next step.
    plan = greedy_plan([60, 90, 20], [50, 45, 30])
    assert plan == [[(90, [0, 1]), (20, [2])], [(60, [0, 1])]]
    assert greedy_estimate([60, 90, 20], [50, 45, 30]) == 2


def test_first_fit_plan_is_legal() -> None:
    inst = make([120, 80, 75, 60, 40, 30, 30], [70, 60, 50])
    text = "\n".join(f"Step {k}: {s}" for k, s in enumerate(first_fit_plan(inst.boxes, inst.lifters), 1))
    assert TASK.check(inst, text).valid


def test_solver_beats_greedy_and_proves_optimum() -> None:
    # Greedy puts 50 with lifters 0,1 and wastes them; the optimum pairs the boxes to fit: 2 steps.
    inst = make([50, 40, 30, 20, 20], [30, 25, 20, 40])
    ref = TASK.solve(inst, 10)
    assert ref.proven and ref.cost == ref.lower_bound == 2
    verdict = TASK.check(inst, ref.answer)
    assert verdict.valid and verdict.metrics["cost"] == 2


def test_solver_proves_infeasibility_of_fewer_steps() -> None:
    # Each 15 needs both lifters, so the 5 cannot share a step with one: 4 steps (the LP says 3.5).
    result = solve_boxlift([15, 15, 15, 5], [10, 10], budget_s=10)
    assert result.steps == 4 and result.proven
    # Each 60 needs two of the five lifters, so a step holds two boxes: 3 steps, while the counting and
    # lifter-time bounds say 2; the configuration LP (2.5) and the CP-SAT check of T=2 both close the gap.
    boxes, lifters = [60] * 5, [50] * 5
    assert lower_bound(aggregate(boxes, lifters))[0] == 2
    result = solve_boxlift(boxes, lifters, budget_s=10)
    assert result.steps == 3 and result.proven
    assert result.bound_method in {"configuration LP", "cp-sat infeasibility of fewer steps"}
    assert config_bound(boxes, lifters).lp_value == pytest.approx(2.5)
    assert feasible_in(aggregate(boxes, lifters), 2, 10, 1) == ("infeasible", None)
    verdict, plan = feasible_in(aggregate(boxes, lifters), 3, 10, 1)
    assert verdict == "feasible"
    text = "\n".join(f"Step {k}: {s}" for k, s in enumerate(plan, 1))
    assert TASK.check(make(boxes, lifters), text).valid


def test_lp_diving_finds_the_optimum_of_a_published_style_instance() -> None:
    boxes = [351, 64, 363, 78, 283, 68, 211, 200, 288, 295, 319, 271]
    lifters = [134, 184, 163, 144, 109, 179, 64]
    plan = dive(boxes, lifters, budget_s=30)
    text = "\n".join(f"Step {k}: {s}" for k, s in enumerate(plan, 1))
    verdict = TASK.check(make(boxes, lifters, budget=len(plan)), text)
    assert verdict.valid
    assert len(plan) >= config_bound(boxes, lifters).bound


def test_solver_without_time_returns_heuristic_and_bound() -> None:
    result = solve_boxlift([60] * 5, [50] * 5, budget_s=0)
    assert result.steps == 3 and result.lower_bound == 2 and not result.proven


# -- incremental interface ---------------------------------------------------------------------
def test_incremental_interface_reaches_goal() -> None:
    state = TASK.initial_state(SMALL)
    acts = {a.text: a for a in TASK.legal_actions(SMALL, state)}
    assert "(50, [0, 1])" in acts and "(50, [0, 1, 2])" not in acts  # minimal groups only
    step1 = [acts["(50, [0, 1])"], acts["(40, [3])"], acts["(20, [2])"]]
    state = TASK.apply_step(SMALL, state, step1)
    assert state == (30, 20)
    acts = {a.text: a for a in TASK.legal_actions(SMALL, state)}
    step2 = [acts["(30, [0])"], acts["(20, [1])"]]
    with pytest.raises(IllegalAction) as err:
        TASK.apply_step(SMALL, state, [acts["(30, [0])"], acts["(20, [0])"]])
    assert err.value.code == "lifter_reused"
    state = TASK.apply_step(SMALL, state, step2)
    assert TASK.is_goal(SMALL, state) and TASK.distance_to_goal(SMALL, state) == 0
    assert TASK.check(SMALL, TASK.assemble(SMALL, [step1, step2])).valid


def test_prompt_states_budget_and_its_example_is_legal() -> None:
    text = TASK.prompt(SMALL)
    assert "at most 3 steps" in text and str(SMALL.boxes) in text
    example = make([50, 40, 30, 20, 20], [30, 25, 20, 40], budget=2)
    assert TASK.check(example, text).valid  # the last <<<...>>> span is the example answer


# -- frozen instances --------------------------------------------------------------------------
FROZEN = store.load_instances("boxlift")


def test_frozen_instances_regenerate_and_are_distinct() -> None:
    fresh = list(store.generate_instances(TASK, SPEC))
    assert len(FROZEN) == len(fresh) == 140
    by_id = {inst.id: inst for inst in FROZEN}
    for inst in fresh:
        assert by_id[inst.id].model_dump(exclude={"reference"}) == inst.model_dump(exclude={"reference"})
    assert len({inst.content_key() for inst in FROZEN}) == 140


def test_frozen_references_are_valid_under_both_scorings() -> None:
    for inst in FROZEN:
        ref = inst.reference
        assert ref is not None, inst.id
        assert ref.lower_bound <= ref.cost <= inst.step_budget
        assert ref.proven == (ref.cost == ref.lower_bound)
        for scoring in Scoring:
            verdict = TASK.check(inst, ref.answer, scoring)
            assert verdict.valid, (inst.id, verdict)
            assert verdict.metrics["cost"] == ref.cost
