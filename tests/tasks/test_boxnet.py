"""BoxNet: every validator rule, the paper leniencies, malformed answers, generator, frozen references, solver."""

from __future__ import annotations

import json
from collections import deque
from itertools import product

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from csp.tasks.base import IllegalAction, Scoring, get_task
from csp.tasks.boxnet.answer import load_pairs
from csp.tasks.boxnet.models import BoxnetInstance
from csp.tasks.store import generate_instances, load_instances, load_spec

TASK = get_task("boxnet")


def make(boxes: dict, targets: dict, rows: int = 2, cols: int = 3) -> BoxnetInstance:
    return BoxnetInstance(task="boxnet", id="x", tier=1, seed=0, rows=rows, cols=cols, boxes=boxes, targets=targets)


@pytest.fixture
def inst() -> BoxnetInstance:
    # blue goes right then into its target; red goes down then in; green starts on its target.
    return make({"blue": (0.5, 0.5), "red": (0.5, 1.5), "green": (1.5, 2.5)},
                {"blue": (0.5, 1.5), "red": (1.5, 1.5), "green": (1.5, 2.5)})


def answer(*steps: dict) -> str:
    return json.dumps(list(steps))


GOOD = [
    {"Agent[0.5, 0.5]": "move(box_blue, square[0.5, 1.5])", "Agent[0.5, 1.5]": "move(box_red, square[1.5, 1.5])",
     "Agent[1.5, 2.5]": "move(box_green, target_green)"},
    {"Agent[0.5, 1.5]": "move(box_blue, target_blue)", "Agent[1.5, 1.5]": "move(box_red, target_red)"},
]


def test_good_plan_is_valid_under_both_scorings(inst):
    for scoring in Scoring:
        verdict = TASK.check(inst, answer(*GOOD), scoring)
        assert verdict.valid, verdict
        assert verdict.metrics["cost"] == 2 and verdict.metrics["actions"] == 5


def with_first(extra: dict) -> str:
    return answer({**GOOD[0], **extra}, GOOD[1])


@pytest.mark.parametrize("text, code", [
    (with_first({"Robot[0.5, 0.5]": "move(box_blue, square[0.5, 1.5])"}), "bad_agent"),
    (with_first({"Agent[2.5, 0.5]": "move(box_blue, square[1.5, 0.5])"}), "agent_off_grid"),
    (with_first({"Agent[-0.5, 0.5]": "move(box_blue, square[0.5, 0.5])"}), "agent_off_grid"),
    (with_first({"Agent[1.0, 0.5]": "move(box_blue, square[0.5, 0.5])"}), "agent_off_grid"),
    ('[{"Agent[0.5, 0.5]": "move(box_blue, square[0.5, 1.5])", "Agent[0.5, 0.5]": "move(box_blue, square[1.5, 0.5])"}]',
     "duplicate_agent"),
    (answer({"Agent[0.5, 0.5]": "push(box_blue)"}), "bad_action"),
    (answer({"Agent[0.5, 0.5]": "move(box_blue, table)"}), "bad_action"),
    (answer({"Agent[0.5, 1.5]": "move(target_blue, square[0.5, 0.5])"}), "unknown_box"),
    (answer({"Agent[0.5, 0.5]": "move(box_yellow, square[0.5, 1.5])"}), "unknown_box"),
    (answer({"Agent[0.5, 0.5]": "move(box_blue, square[0.5, 1.5])", "Agent[0.5, 1.5]": "move(box_blue, target_blue)"}),
     "box_moved_twice"),
    (answer({"Agent[1.5, 2.5]": "move(box_green, target_green)"}, {"Agent[1.5, 2.5]": "move(box_green, target_green)"}),
     "box_gone"),
    (answer({"Agent[1.5, 0.5]": "move(box_blue, square[0.5, 0.5])"}), "box_not_in_square"),
    (answer({"Agent[0.5, 0.5]": "move(box_blue, square[-0.5, 0.5])"}), "destination_off_grid"),
    (answer({"Agent[0.5, 0.5]": "move(box_blue, square[0.5, 3.5])"}), "destination_off_grid"),
    (answer({"Agent[0.5, 0.5]": "move(box_blue, square[1.5, 1.5])"}), "not_adjacent"),
    (answer({"Agent[0.5, 0.5]": "move(box_blue, square[0.5, 0.5])"}), "not_adjacent"),
    (answer({"Agent[1.5, 2.5]": "move(box_green, target_red)"}), "wrong_target"),
    (answer({"Agent[0.5, 0.5]": "move(box_blue, target_blue)"}), "target_not_here"),
    (answer(GOOD[0]), "boxes_left"),
    (answer(), "boxes_left"),
])
def test_each_rule_has_its_code(inst, text, code):
    verdict = TASK.check(inst, text, Scoring.STRICT)
    assert not verdict.valid and verdict.code == code, verdict


@pytest.mark.parametrize("text", [
    "", "no plan here", "[{", '{"Agent[0.5, 0.5]": "move(box_blue, target_blue)"}', "[1, 2]",
    '[{"Agent[0.5, 0.5]": 3}]', '[[["Agent[0.5, 0.5]", "move(box_blue, target_blue)"]]]', "[{1: 'move(box_blue, target_blue)'}]",
    "<<<[{'Agent[0.5, 0.5]': move(box_blue)}]>>>",
])
def test_malformed_answers_are_verdicts(inst, text):
    for scoring in Scoring:
        verdict = TASK.check(inst, text, scoring)
        assert not verdict.valid and verdict.code in {"malformed", "boxes_left"}, verdict


def test_fences_prose_and_python_literals_are_read(inst):
    text = "Plan below.\n```json\n" + answer(*GOOD) + "\n```\nDone."
    assert TASK.check(inst, text).valid
    literal = "<<<" + repr(GOOD) + ">>> I hope this helps [1]."
    assert TASK.check(inst, literal).valid


def test_python_literal_duplicates_are_kept():
    value = load_pairs("[{'a': 'x', 'a': 'y'}]")
    assert list(value[0]) == [("a", "x"), ("a", "y")]


# -- paper scoring ------------------------------------------------------------------------------
def test_paper_applies_actions_in_sequence(inst):
    # blue is pushed into the target square and put in by that square's arm within one step
    text = answer({"Agent[0.5, 0.5]": "move(box_blue, square[0.5, 1.5])", "Agent[0.5, 1.5]": "move(box_blue, target_blue)",
                   "Agent[1.5, 2.5]": "move(box_green, target_green)"},
                  {"Agent[0.5, 1.5]": "move(box_red, square[1.5, 1.5])"},
                  {"Agent[1.5, 1.5]": "move(box_red, target_red)"})
    assert TASK.check(inst, text, Scoring.PAPER).valid
    assert TASK.check(inst, text, Scoring.STRICT).code == "box_moved_twice"


def test_paper_skips_illegal_actions(inst):
    text = answer({**GOOD[0], "Agent[1.5, 0.5]": "move(box_red, x)"},
                  {"Agent[0.5, 0.5]": "move(box_blue, square[1.5, 0.5])", **GOOD[1]})
    verdict = TASK.check(inst, text, Scoring.PAPER)
    assert verdict.valid and verdict.metrics["skipped_actions"] == 2
    assert TASK.check(inst, text, Scoring.STRICT).code == "box_moved_twice"
    off = answer({**GOOD[0], "Agent[9.5, 9.5]": "move(box_red, x)"}, GOOD[1])
    assert TASK.check(inst, off, Scoring.STRICT).code == "agent_off_grid"
    assert TASK.check(inst, answer(GOOD[0], {"Agent[0.5, 0.5]": "move(box_blue, square[1.5, 0.5])", **GOOD[1]}),
                      Scoring.STRICT).code == "box_not_in_square"


def test_paper_keeps_the_last_duplicate_key(inst):
    text = ('[{"Agent[0.5, 0.5]": "move(box_blue, square[1.5, 0.5])", "Agent[0.5, 0.5]": "move(box_blue, square[0.5, 1.5])", '
            '"Agent[0.5, 1.5]": "move(box_red, square[1.5, 1.5])", "Agent[1.5, 2.5]": "move(box_green, target_green)"}, '
            + json.dumps(GOOD[1]) + "]")
    assert TASK.check(inst, text, Scoring.PAPER).valid
    assert TASK.check(inst, text, Scoring.STRICT).code == "duplicate_agent"


def test_paper_lets_targets_be_pushed(inst):
    text = answer({"Agent[0.5, 0.5]": "move(box_blue, square[0.5, 1.5])", "Agent[1.5, 1.5]": "move(target_red, square[0.5, 1.5])",
                   "Agent[1.5, 2.5]": "move(box_green, target_green)"},
                  {"Agent[0.5, 1.5]": "move(box_blue, target_blue)"}, {"Agent[0.5, 1.5]": "move(box_red, target_red)"})
    assert TASK.check(inst, text, Scoring.PAPER).valid
    assert TASK.check(inst, text, Scoring.STRICT).code == "unknown_box"


@pytest.mark.parametrize("step", [
    {"Agent[9.5, 9.5]": "move(box_red, x)"},  # a key naming no square
    {"Agent0": "move(box_red, x)"},  # a key with one number
    {"Agent[0.5, 2.5]": "move(box_blue, square[0.5, 3.5])"},  # an adjacent square off the grid
])
def test_paper_fails_what_the_published_checker_raises_on(step):
    inst = make({"blue": (0.5, 2.5)}, {"blue": (0.5, 0.5)}, rows=1, cols=3)
    assert TASK.check(inst, answer(step), Scoring.PAPER).code == "published_crash"


@pytest.mark.parametrize(("text", "code"), [
    ("<<<" + json.dumps(GOOD) + ">>>", "ok"),
    (json.dumps(GOOD), "ok"),  # no span: the re-extraction is the text itself
    ("<<<" + repr(GOOD) + ">>>", "malformed"),  # Python quotes: json.loads fails
    ("<<<```json\n" + json.dumps(GOOD) + "\n```>>>", "malformed"),
    ("<<<" + json.dumps(GOOD).replace(", square", ",square") + ">>>", "boxes_left"),  # `,\s` needed
    ("<<<" + json.dumps(GOOD).replace("move(", "Move(") + ">>>", "boxes_left"),
    ("<<<" + json.dumps(GOOD) + ">>> wrapped in <<< and >>>", "malformed"),  # the last span is prose
    ("<<<" + json.dumps({"a": GOOD}) + ">>>", "malformed"),
    ("<<<[" + json.dumps(GOOD[0]) + ", 3]>>>", "malformed"),
])
def test_paper_is_the_published_checker_format_included(inst, text, code):
    assert TASK.check(inst, text, Scoring.PAPER).code == code


@pytest.mark.parametrize("text", [
    "Costs [1, 2] aside:\n<<<" + json.dumps(GOOD) + ">>>\nI wrapped it in <<< and >>>.",
    "<<<" + json.dumps(GOOD).replace("Agent[0.5, 0.5]", "agent[0.50,0.5]").replace("move(", "Move(")
    .replace("box_blue", "Box_Blue") + ">>>",
    "<<<" + json.dumps(GOOD, ensure_ascii=False).replace("0.5]", "０.５]") + ">>>",
])
def test_strict_reads_ordinary_llm_formatting(inst, text):
    verdict = TASK.check(inst, text)
    assert verdict.valid and verdict.metrics["cost"] == 2, verdict


@pytest.mark.parametrize("text", [
    "[{'Agent[0.5, 0.5]': 'move(box_blue, square[0.5, 1.5])', 'Agent[0.5, 0.5]': 'move(box_blue, square[1.5, 0.5])'}]",
    '[{"Agent[0.5, 0.5]": "move(box_blue, square[0.5, 1.5])", "agent[0.50, 0.5]": "move(box_red, square[1.5, 1.5])"}]',
])
def test_repeated_keys_are_refused_in_every_notation(inst, text):
    assert TASK.check(inst, text).code == "duplicate_agent"


_KEY_SPELLINGS = [lambda x, y: f"Agent[{x}, {y}]", lambda x, y: f"agent[{x},{y}]", lambda x, y: f"AGENT [ {x}0 , {y} ]"]
_ACT_SPELLINGS = [str, lambda a: a.replace("move(", "Move("), lambda a: a.replace(", ", ",").upper()]


@settings(max_examples=100, deadline=None)
@given(st.lists(st.lists(st.tuples(st.sampled_from([0.5, 1.5, 2.5]), st.sampled_from([0.5, 1.5, 2.5]),
                                   st.sampled_from(["blue", "red", "green"]),
                                   st.sampled_from(["square[0.5, 1.5]", "square[1.5, 1.5]", "target_{}", "target_red"])),
                         max_size=3), min_size=1, max_size=3), st.data())
def test_every_spelling_read_gives_the_canonical_verdict(steps, data):
    inst = make({"blue": (0.5, 0.5), "red": (0.5, 1.5), "green": (1.5, 2.5)},
                {"blue": (0.5, 1.5), "red": (1.5, 1.5), "green": (1.5, 2.5)})
    canonical, respelt = [], []
    for step in steps:
        pairs = [(f"Agent[{x}, {y}]", f"move(box_{c}, {d.format(c)})") for x, y, c, d in step]
        canonical.append("{" + ", ".join(f"{json.dumps(k)}: {json.dumps(v)}" for k, v in pairs) + "}")
        spelt = [(data.draw(st.sampled_from(_KEY_SPELLINGS))(x, y), data.draw(st.sampled_from(_ACT_SPELLINGS))(v))
                 for (x, y, _c, _d), (_k, v) in zip(step, pairs, strict=True)]
        respelt.append("{" + ", ".join(f"{json.dumps(k)}: {json.dumps(v)}" for k, v in spelt) + "}")
    want = TASK.check(inst, "[" + ", ".join(canonical) + "]")
    got = TASK.check(inst, "[" + ", ".join(respelt) + "]")
    assert (got.valid, got.code, got.step, got.metrics.get("cost")) == (want.valid, want.code, want.step,
                                                                         want.metrics.get("cost"))


def test_paper_fails_when_boxes_remain(inst):
    verdict = TASK.check(inst, answer(GOOD[0]), Scoring.PAPER)
    assert not verdict.valid and verdict.code == "boxes_left"


# -- generator and frozen instances -----------------------------------------------------------
def test_generator_is_deterministic_and_respects_tiers():
    spec = load_spec("boxnet")
    for tier, params in enumerate(spec.tiers, start=1):
        a = TASK.generate(spec, tier, 123 + tier, "t")
        assert a == TASK.generate(spec, tier, 123 + tier, "t")
        assert (a.rows, a.cols) == (params.rows, params.cols)
        assert list(a.boxes) == list(a.targets) == ["blue", "red", "green"]


def test_frozen_instances_match_regeneration_and_are_distinct():
    spec = load_spec("boxnet")
    frozen = load_instances("boxnet")
    fresh = list(generate_instances(TASK, spec))
    assert len(frozen) == len(fresh) == 140
    strip = {"reference"}
    assert sorted(i.model_dump(exclude=strip).items().__repr__() for i in frozen) == sorted(
        i.model_dump(exclude=strip).items().__repr__() for i in fresh)
    assert len({i.content_key() for i in frozen}) == 140


def test_frozen_references_are_valid_and_proven():
    for inst in load_instances("boxnet"):
        ref = inst.reference
        assert ref is not None and ref.proven and ref.lower_bound == ref.cost
        for scoring in Scoring:
            verdict = TASK.check(inst, ref.answer, scoring)
            assert verdict.valid and verdict.metrics["cost"] == ref.cost, (inst.id, scoring, verdict)


def test_prompt_example_parses_and_is_legal():
    inst = load_instances("boxnet")[-1]
    text = TASK.prompt(inst)
    line = next(x for x in text.splitlines() if x.startswith("[{"))
    plan = TASK.parse(line)
    assert not hasattr(plan, "code")
    (key, value), = plan.steps[0]
    TASK.apply_step(inst, TASK.initial_state(inst), [a for a in TASK.legal_actions(inst, TASK.initial_state(inst))
                                                    if a.robot == key and a.text == value])


# -- solver against brute force, incremental interface -----------------------------------------
def bfs_steps(inst: BoxnetInstance) -> int:
    """Fewest steps by breadth-first search over joint states through the incremental interface."""
    start = TASK.initial_state(inst)
    seen = {start}
    queue = deque([(start, 0)])
    while queue:
        state, depth = queue.popleft()
        if TASK.is_goal(inst, state):
            return depth
        by_arm: dict[str, list] = {}
        for action in TASK.legal_actions(inst, state):
            by_arm.setdefault(action.robot, [None]).append(action)
        for combo in product(*by_arm.values()):
            nxt = TASK.apply_step(inst, state, [a for a in combo if a is not None])
            if nxt not in seen:
                seen.add(nxt)
                queue.append((nxt, depth + 1))
    raise AssertionError("no plan")


def test_solver_matches_brute_force_on_small_instances():
    small = [i for i in load_instances("boxnet") if i.rows * i.cols <= 4][::4]
    crowded = make({"blue": (0.5, 0.5), "red": (0.5, 0.5), "green": (0.5, 0.5)},
                   {"blue": (0.5, 2.5), "red": (0.5, 2.5), "green": (0.5, 1.5)}, rows=1, cols=3)
    for inst in [*small, crowded]:
        ref = TASK.solve(inst, 5.0)
        assert ref.proven and ref.cost == bfs_steps(inst), inst
    # three boxes share one arm, so the last leaves at step 3: one more step than the distance bound of 3
    assert TASK.solve(crowded, 5.0).cost == 4


def test_incremental_interface_round_trip(inst):
    state = TASK.initial_state(inst)
    actions = {(a.robot, a.text): a for a in TASK.legal_actions(inst, state)}
    steps = [[actions[k] for k in GOOD[0].items()]]
    state = TASK.apply_step(inst, state, steps[0])
    actions = {(a.robot, a.text): a for a in TASK.legal_actions(inst, state)}
    steps.append([actions[k] for k in GOOD[1].items()])
    state = TASK.apply_step(inst, state, steps[1])
    assert TASK.is_goal(inst, state) and TASK.distance_to_goal(inst, state) == 0
    assert TASK.check(inst, TASK.assemble(inst, steps)).valid
    first = TASK.legal_actions(inst, TASK.initial_state(inst))[0]
    with pytest.raises(IllegalAction) as err:
        TASK.apply_step(inst, TASK.initial_state(inst), [first, first])
    assert err.value.code == "duplicate_agent"


def test_render_draws_instance_and_plan(tmp_path):
    from csp.report.render import UnreadableAnswer, render

    inst = load_instances("boxnet")[-1]
    assert render("boxnet", inst, inst.reference.answer, tmp_path / "a.png").stat().st_size > 0
    assert render("boxnet", inst, inst.reference.answer, tmp_path / "b.gif", gif=True, frames=2).stat().st_size > 0
    with pytest.raises(UnreadableAnswer):  # an answer that is no plan is said to be one, never drawn as the instance
        render("boxnet", inst, "not a plan", tmp_path / "c.png")
    assert not (tmp_path / "c.png").exists()


HOSTILE = ["<<<" + "[" * 3000 + ">>>", "<<<" + "{" * 100_000 + ">>>", "[{'a': '\x00'}]", "[{\"a\": \"\udcff\"}]",
           "\x1b[31m[{}]\x1b[0m", "[" * 50 + "{'x': 1}" + "]" * 50, "x" * 2_000_000, "<<<" * 1000 + ">>>" * 1000]


@pytest.mark.parametrize("text", HOSTILE, ids=range(len(HOSTILE)))
def test_hostile_text_is_a_verdict_never_an_exception(text):
    plan = TASK.parse(text)  # must not raise
    for scoring in Scoring:
        verdict = TASK.check(make({"blue": (0.5, 0.5)}, {"blue": (0.5, 1.5)}), text, scoring)
        assert not verdict.valid and verdict.code != "validator_error", (plan, verdict)
