"""Attacks on the scoring of the five discrete tasks: wrong answers accepted, right ones refused,
costs misstated, hostile text that raises or hangs. Each test holds an answer that broke a rule
before its fix (see the task modules) and must keep failing the same way."""

from __future__ import annotations

import json
import re
import time
from functools import cache

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from csp.published.paper import _SPAN, spans
from csp.tasks import store
from csp.tasks.base import Reference, Scoring, Verdict, get_task, task_names
from csp.tasks.blocksworld.models import BlocksworldInstance
from csp.tasks.boxlift.models import BoxLiftInstance
from csp.tasks.boxnet.models import BoxnetInstance
from csp.tasks.boxnet_v2.task import BoxnetV2Instance
from csp.tasks.gridworld.task import GridworldInstance

# Every task with a released checker (its class says how the paper's evaluation read answers).
TASKS = tuple(name for name in task_names() if get_task(name).offers.paper_reading is not None)
STRICT, PAPER = Scoring.STRICT, Scoring.PAPER
HUGE = "9" * 5000  # more digits than int() converts (4300) and than a float holds (it becomes inf)

BW = BlocksworldInstance(task="blocksworld", id="x", tier=1, seed=0, initial=[["I"], [], []], goal=[[], ["I"], []])
GW = GridworldInstance(task="gridworld", id="x", tier=1, seed=0, rows=2, cols=2, obstacles=[], goals=["C1,2"], start="C1,1")
BN = BoxnetInstance(task="boxnet", id="x", tier=1, seed=0, rows=1, cols=2, boxes={"red": (0.5, 0.5)},
                    targets={"red": (0.5, 1.5)})
BN_OK = [{"Agent[0.5, 0.5]": "move(box_red, square[0.5, 1.5])"}, {"Agent[0.5, 1.5]": "move(box_red, target_red)"}]
V2 = BoxnetV2Instance(task="boxnet_v2", id="x", tier=1, seed=0, rows=1, cols=2, initial={"box1": "C1,1"},
                      goal={"box1": "C1,2"})


@cache
def instances(name: str) -> list:
    return store.load_instances(name)


def _answers_in_json(name: str) -> bool:
    try:
        json.loads(instances(name)[0].reference.answer)
    except ValueError:
        return False
    return True


# The tasks whose answers are JSON (their stored references are), for the JSON-reading cases.
JSON_TASKS = tuple(name for name in TASKS if _answers_in_json(name))


def check(name: str, instance, text: str, scoring: Scoring = STRICT) -> Verdict:
    return get_task(name).check(instance, text, scoring)


# -- (d) huge numbers were a validator crash (int() digit limit, int(inf)) -------------------
@pytest.mark.parametrize(("name", "instance", "text", "code"), [
    ("gridworld", GW, json.dumps([f"C{HUGE},1"]), "off_grid"),
    ("gridworld", GW, json.dumps(["C1,1", f"C1,{HUGE}"]), "off_grid"),
    ("boxnet_v2", V2, json.dumps([{f"box{HUGE}": "C1,1"}]), "wrong_boxes"),
    ("boxnet_v2", V2, json.dumps([{"box1": f"C1,{HUGE}"}]), "unknown_cell"),
    ("boxnet", BN, json.dumps([{f"Agent[{HUGE}.5, 0.5]": "move(box_red, target_red)"}]), "agent_off_grid"),
    ("boxnet", BN, json.dumps([{"Agent[0.5, 0.5]": f"move(box_red, square[0.5, {HUGE[:400]}])"}]),
     "destination_off_grid"),
    ("blocksworld", BW, f"Move I from 1 to {HUGE}", "unknown_stack"),
])
def test_a_huge_number_is_out_of_range_not_a_validator_error(name, instance, text, code) -> None:
    verdict = check(name, instance, text)
    assert (verdict.valid, verdict.code) == (False, code), verdict.message
    assert check(name, instance, text, PAPER).code != "validator_error"


def test_a_huge_box_number_is_still_only_its_own_box() -> None:
    # Unpadding as text, not int(): box0001 is box1, a 5000-digit number is no box of the instance.
    state = {"box0001": "C1,1"}
    assert check("boxnet_v2", V2, json.dumps([state, {"box1": "C1,2"}])).valid
    assert check("boxnet_v2", V2, json.dumps([{"box1": "C1,1", f"box{'0' * 5000}1": "C1,1"}])).code == "duplicate_box"


# -- (a) spellings that changed the object ---------------------------------------------------
def test_blocksworld_a_non_ascii_letter_is_no_block_even_if_upper_maps_it_onto_one() -> None:
    # str.upper maps the dotless i onto I; NFKC does not, so it is another letter.
    assert check("blocksworld", BW, "<<<\nMove ı from 1 to 2\n>>>").code == "unknown_block"
    for block in ("I", "i", "Ｉ"):  # ASCII in any case and NFKC full-width stay read
        assert check("blocksworld", BW, f"<<<\nMove {block} from 1 to 2\n>>>").valid


@pytest.mark.parametrize("dest", ["2.5", "2:3", "2.0", "2.3"])
def test_blocksworld_a_destination_with_a_decimal_tail_is_no_stack(dest) -> None:
    verdict = check("blocksworld", BW, f"<<<\nMove I from 1 to {dest}\n>>>")
    assert (verdict.valid, verdict.code) == (False, "unknown_stack"), verdict.message


@pytest.mark.parametrize("line", ["Move I from 1 to 2.", "Move I from 1 to 2:", "Move I from 1 to 2. Done.",
                                  "Move I from 1 to 2; done"])
def test_blocksworld_punctuation_after_a_destination_still_ends_it(line) -> None:
    assert check("blocksworld", BW, f"<<<\n{line}\n>>>").valid


@pytest.mark.parametrize("line", ["Move I from 1 to 2 to 3", "Move I from 1 to 2 to stack 3",
                                  "Move I from 1 to 2 (then from 3)"])
def test_blocksworld_a_move_naming_a_second_endpoint_is_malformed(line) -> None:
    # Readers differ on which stack "to 2 to 3" means; strict reads neither, in every position.
    verdict = check("blocksworld", BW, f"<<<\n{line}\n>>>")
    assert (verdict.valid, verdict.code) == (False, "malformed"), verdict.message
    assert check("blocksworld", BW, "<<<\nMove I from 1 to 2 (I is now on its goal)\n>>>").valid


@pytest.mark.parametrize(("where", "text", "code"), [
    ("agent", "Agent[0.50000000000000001, 0.5]", "agent_off_grid"),
    ("agent", "Agent[0.5, 0.4999999999999999999]", "agent_off_grid"),
    ("dest", "square[0.5, 1.50000000000000001]", "destination_off_grid"),
    ("dest", "square[0.5, 1.5000000000000000000000000000001]", "destination_off_grid"),
])
def test_boxnet_coordinates_are_read_exactly_not_rounded_through_float(where, text, code) -> None:
    if where == "agent":
        plan = [{text: BN_OK[0]["Agent[0.5, 0.5]"]}, BN_OK[1]]
    else:
        plan = [{"Agent[0.5, 0.5]": f"move(box_red, {text})"}, BN_OK[1]]
    verdict = check("boxnet", BN, json.dumps(plan))
    assert (verdict.valid, verdict.code) == (False, code), verdict.message


@pytest.mark.parametrize("agent", ["Agent[0.5, 0.5]", "Agent[.5, .5]", "Agent[0.50, 0.500]", "agent[00.5,0.5]"])
def test_boxnet_exact_reading_keeps_every_spelling_of_a_centre(agent) -> None:
    assert check("boxnet", BN, json.dumps([{agent: BN_OK[0]["Agent[0.5, 0.5]"]}, BN_OK[1]])).valid


# -- (c) the ratio: a released checker's leniency must not make a plan look better than optimal --
def test_paper_reports_no_ratio_so_a_lenient_release_cannot_beat_the_proven_optimum() -> None:
    # 1 x 3 strip: strict needs 3 steps (push, push, into target); the released checker applies a
    # step's actions to the live state, so one step pushes the box twice and drops it in.
    instance = BoxnetInstance(task="boxnet", id="x", tier=1, seed=0, rows=1, cols=3, boxes={"red": (0.5, 0.5)},
                              targets={"red": (0.5, 2.5)})
    instance.reference = get_task("boxnet").solve(instance, 10)
    assert (instance.reference.cost, instance.reference.proven) == (3, True)
    live = [{"Agent[0.5, 0.5]": "move(box_red, square[0.5, 1.5])", "Agent[0.5, 1.5]": "move(box_red, square[0.5, 2.5])",
             "Agent[0.5, 2.5]": "move(box_red, target_red)"}]
    paper = check("boxnet", instance, json.dumps(live), PAPER)
    assert paper.valid and paper.metrics["cost"] == 1 and "ratio" not in paper.metrics
    assert check("boxnet", instance, json.dumps(live)).code == "box_moved_twice"
    assert check("boxnet", instance, instance.reference.answer).metrics["ratio"] == 1.0


def _cheaper_variants(name: str, answer: str):
    """Plans one step shorter than the reference: drop one step, or (BoxLift, BoxNet) merge two."""
    if name == "blocksworld":
        lines = answer.splitlines()
        yield from ("\n".join(lines[:i] + lines[i + 1:]) for i in range(len(lines)))
    elif name == "boxlift":
        steps = [line.split(":", 1)[1].strip() for line in answer.splitlines()]
        for i in range(len(steps)):
            for j in range(i + 1, len(steps)):
                merged = [s for k, s in enumerate(steps) if k not in (i, j)] + [steps[i][:-1] + ", " + steps[j][1:]]
                yield "\n".join(f"Step {k + 1}: {s}" for k, s in enumerate(merged))
    else:
        items = json.loads(answer)
        first = 1 if name in ("gridworld", "boxnet_v2") else 0  # the start cell / initial state stays
        yield from (json.dumps(items[:i] + items[i + 1:]) for i in range(first, len(items)))
        if name == "boxnet":
            yield from (json.dumps(items[:i] + [{**items[i], **items[i + 1]}] + items[i + 2:])
                        for i in range(len(items) - 1))


@pytest.mark.parametrize("name", TASKS)
def test_no_plan_cheaper_than_a_proven_reference_is_accepted(name) -> None:
    tried = 0
    for instance in instances(name)[::4]:
        ref = instance.reference
        assert ref is not None
        for text in _cheaper_variants(name, ref.answer):
            tried += 1
            verdict = check(name, instance, text)
            assert not (ref.proven and verdict.valid), (instance.id, text)
            assert not verdict.valid or verdict.metrics["ratio"] >= ref.lower_bound / ref.cost
    assert tried > 50


# -- (e) every stored reference is a right answer in both scorings ----------------------------
@pytest.mark.parametrize("name", TASKS)
def test_every_stored_reference_passes_strict_and_paper_at_ratio_one(name) -> None:
    task = get_task(name)
    for instance in instances(name):
        ref = instance.reference
        assert isinstance(ref, Reference) and ref.lower_bound <= ref.cost
        assert ref.proven == (ref.lower_bound == ref.cost), instance.id
        strict = task.check(instance, f"<<<{ref.answer}>>>", STRICT)
        assert strict.valid and strict.metrics["ratio"] == 1.0, (instance.id, strict.message)
        paper = task.check(instance, f"<<<{ref.answer}>>>", PAPER)
        assert paper.valid and paper.metrics["cost"] == ref.cost, (instance.id, paper.message)


# -- (b) ordinary LLM formatting around a right answer -----------------------------------------
FORMATS = {
    "fence": lambda a: f"Here is the plan.\n```json\n{a}\n```\n",
    "fence in span": lambda a: f"<<<\n```\n{a}\n```\n>>>",
    "span in fence": lambda a: f"```\n<<<\n{a}\n>>>\n```",
    "markers on own lines": lambda a: f"Final answer:\n<<<\n{a}\n>>>\n",
    "trailing whitespace": lambda a: "<<<" + "\n".join(line + "  \t" for line in a.splitlines()) + "  >>>  ",
    "crlf": lambda a: "Answer:\r\n<<<\r\n" + a.replace("\n", "\r\n") + "\r\n>>>\r\n",
    "bom": lambda a: "\ufeff<<<" + a + ">>>",
    "prose with brackets": lambda a: "I tried [1, 2] and {x} first.\n<<<" + a + ">>>\nThis is optimal.",
}


@pytest.mark.parametrize("name", TASKS)
@pytest.mark.parametrize("form", sorted(FORMATS))
def test_strict_reads_ordinary_formatting_around_every_tiers_reference(name, form) -> None:
    for instance in instances(name)[::20]:
        verdict = check(name, instance, FORMATS[form](instance.reference.answer))
        assert verdict.valid and verdict.metrics["ratio"] == 1.0, (instance.id, verdict.message)


@pytest.mark.parametrize("name", JSON_TASKS)
def test_strict_reads_json_with_trailing_commas_and_python_literals(name) -> None:
    for instance in instances(name)[::35]:
        value = json.loads(instance.reference.answer)
        commas = re.sub(r"([\]}\"])(\s*[\]}])", r"\1,\2", instance.reference.answer)
        for text in (repr(value), commas, json.dumps(value, indent=2)):
            verdict = check(name, instance, f"<<<{text}>>>")
            assert verdict.valid and verdict.metrics["ratio"] == 1.0, (instance.id, text[:60], verdict.message)


# -- (d) hostile text: a verdict for every text, in bounded time ------------------------------
INSTANCES = {name: instances(name)[0] for name in TASKS}
PIECES = ["<<<", ">>>", "[", "]", "{", "}", "(", ")", '"', "'", ",", ":", "Step 1:", "Move A from 1 to 2", "\n",
          "```", "C1,1", "Agent[0.5, 0.5]", "move(box_red, square[0.5, 1.5])", "box1", HUGE, "1e400", "NaN",
          "-0.0", "True", "\x00", "\ud800", "\u202e", "0x1", "１", "\\", "#"]
TEXTS = st.one_of(st.text(max_size=120),
                  st.lists(st.one_of(st.sampled_from(PIECES), st.text(max_size=4)), max_size=30).map("".join))


def _bounded(name: str, text: str) -> None:
    for scoring in (STRICT, PAPER):
        began = time.perf_counter()
        verdict = check(name, INSTANCES[name], text, scoring)
        assert verdict.code != "validator_error", (name, scoring, verdict.message, text[:80])
        assert time.perf_counter() - began < 10, (name, scoring, len(text))


@settings(max_examples=150, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.sampled_from(TASKS), TEXTS)
def test_any_text_gets_a_verdict_in_both_scorings(name, text) -> None:
    _bounded(name, text)


@pytest.mark.parametrize("name", TASKS)
@pytest.mark.parametrize("text", [
    "<<<" * 300_000,  # the released extraction regex rescanned to the end from every `<<<`: minutes
    "x" * 10_000_000, "<<<" + "[" * 100_000 + ">>>", "[" * 3000 + "]" * 3000, "(" * 3000 + ")" * 3000,
    "Step 1: " + "[(1, " * 60 + "[0]" + ")]" * 60, '{"a": ' * 60 + "1" + "}" * 60,
], ids=["unclosed-markers", "10MB", "deep-open", "deep-list", "deep-tuple", "deep-step", "deep-dict"])
def test_hostile_text_gets_a_verdict_in_bounded_time(name, text) -> None:
    _bounded(name, text)


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet="<>a\n", max_size=30))
def test_linear_span_reading_equals_the_released_regex(text) -> None:
    assert spans(text) == _SPAN.findall(text)


@pytest.mark.parametrize(("weight", "valid"), [
    ("50", True), ("50.0", True), ("5e1", True), ("50.", True),
    ("50.0000000000000001", False), ("49.99999999999999999", False), ("5.00000000000000001e1", False), ("1e400", False),
])
def test_boxlift_a_float_weight_is_read_only_when_it_is_exactly_an_integer(weight, valid) -> None:
    # float() rounds 50.0000000000000001 onto 50.0; as written it is no box of 50.
    instance = BoxLiftInstance(task="boxlift", id="x", tier=1, seed=0, boxes=[50, 30], lifters=[40, 20], step_budget=3)
    verdict = check("boxlift", instance, f"<<<Step 1: [({weight}, [0, 1])]\nStep 2: [(30, [0])]>>>")
    assert (verdict.valid, verdict.code) == (valid, "ok" if valid else "malformed"), verdict.message


@pytest.mark.parametrize("line", ["Remove I from 1 to 2", "I'd remove I from 1 to 2"])
def test_blocksworld_move_inside_another_word_is_no_move(line) -> None:
    verdict = check("blocksworld", BW, f"<<<\n{line}\n>>>")
    assert (verdict.valid, verdict.code) == (False, "malformed"), verdict.message


def test_blocksworld_a_trailing_colon_does_not_turn_a_broken_move_into_a_skipped_header() -> None:
    # Without the colon the second line is unknown_stack; with it, it was skipped and the plan passed.
    for tail in ("", ":"):
        verdict = check("blocksworld", BW, f"<<<\nMove I from 1 to 2\nMove I from two to three{tail}\n>>>")
        assert (verdict.valid, verdict.code) == (False, "unknown_stack"), verdict.message
    assert check("blocksworld", BW, "<<<\nMove sequence from start to goal:\nMove I from 1 to 2\n>>>").valid


@pytest.mark.parametrize("broken", ["Move I to 3", "Move I frm 1 to 3", "2. Move I onto 3"])
def test_blocksworld_a_broken_move_of_a_block_is_malformed_not_skipped_prose(broken) -> None:
    # Skipped as prose, the plan without it reached the goal and passed.
    verdict = check("blocksworld", BW, f"<<<\nMove I from 1 to 2\n{broken}\n>>>")
    assert (verdict.valid, verdict.code) == (False, "malformed"), verdict.message
    for prose in ("Move the blocks as follows:", "Move a few blocks around:", "Move a block at a time."):
        assert check("blocksworld", BW, f"<<<\n{prose}\nMove I from 1 to 2\n>>>").valid


BL = BoxLiftInstance(task="boxlift", id="x", tier=1, seed=0, boxes=[50, 30], lifters=[40, 20], step_budget=3)


@pytest.mark.parametrize("answer", [
    "Step 1: [(50, [0, 1])]\nStep 2: [(30, [0])]\nStep 3 [(30, [1])]",  # label without its colon
    "Step 1: [(50, [0, 1])] then [(30, [1])]\nStep 2: [(30, [0])]",  # a second list in a step
])
def test_boxlift_lifts_written_in_a_step_are_never_dropped(answer) -> None:
    # Reading only the step's first list dropped the illegal second lift of the box of 30.
    verdict = check("boxlift", BL, f"<<<{answer}>>>")
    assert (verdict.valid, verdict.code) == (False, "malformed"), verdict.message


@pytest.mark.parametrize("answer", [
    "Step 1: [(50, [0, 1])] (the heavy one, 60 >= 50)\nStep 2: [(30, [0])]",
    "Step 1: **[(50, [0, 1])]**\nStep 2: [(30, [0])] done",
])
def test_boxlift_prose_around_a_steps_list_is_still_read(answer) -> None:
    assert check("boxlift", BL, f"<<<{answer}>>>").valid


@pytest.mark.parametrize("name", JSON_TASKS)
@pytest.mark.parametrize("space", ["\u00a0", "\u202f", "\u3000"])
def test_strict_reads_json_whose_separators_are_unicode_spaces(name, space) -> None:
    # Pasted or typeset output puts no-break spaces between tokens; JSON and Python refuse them.
    for instance in instances(name)[::70]:
        text = json.dumps(json.loads(instance.reference.answer), indent=1).replace(" ", space)
        verdict = check(name, instance, f"<<<{text}>>>")
        assert verdict.valid and verdict.metrics["ratio"] == 1.0, (instance.id, verdict.message)
