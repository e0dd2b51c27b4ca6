"""The mystery variant: renamed prompts leak no plain words, renamed references validate at the plain cost."""

import re

import pytest

from csp.tasks.base import get_task, task_names
from csp.tasks.store import load_instances
from csp.variants import VariantTask, get_variant
from csp.variants.base import _cached
from csp.variants.lexicon import Lexicon

MYSTERY = get_variant("mystery")
WORD = re.compile(r"[A-Za-z]+")

# Kinds and actions a reader would use to recognise each task, written here independently of the
# tasks' own declarations, so a declaration that forgets one fails the test.
KEY_WORDS = {
    "blocksworld": {"block", "stack", "move", "blocksworld"},
    "gridworld": {"robot", "obstacle", "goal", "move", "cell"},
    "boxlift": {"box", "lifter", "lift", "boxlift"},
    "boxnet": {"box", "target", "arm", "agent", "move", "square"},
    "boxnet_v2": {"box", "arm", "robot", "move", "cell"},
    "boxnet3d": {"arm", "box", "bowl", "pick", "place", "region", "border"},
    "shape_formation": {"box", "bowl", "arm", "gripper", "move", "shape"},
    "path_drones": {"drone", "obstacle", "wall", "goal"},
    "path_racecars": {"car", "racecar", "obstacle", "goal"},
}


def sample(name):
    instances = load_instances(name, "test")
    return [instances[0], instances[len(instances) // 2], instances[-1]]


def test_every_task_has_key_words_here():
    assert set(KEY_WORDS) == set(task_names())


@pytest.mark.parametrize("name", sorted(KEY_WORDS))
def test_mystery_prompt_contains_no_plain_entity_or_action_word(name):
    task = get_task(name)
    for inst in sample(name):
        plain, mystery = task.prompt(inst), MYSTERY.prompt(task, inst)
        plain_words = {w.lower() for w in WORD.findall(plain)}
        for key in KEY_WORDS[name]:  # the check below is only worth something if the plain prompt has them
            assert any(w.startswith(key) for w in plain_words), f"{key!r} is not in the plain prompt"
        declared = MYSTERY.lexicon(task, inst).words
        assert sum(1 for w in declared if w.lower() in plain_words) >= len(declared) // 2
        tokens = [w.lower() for w in WORD.findall(mystery)]
        # Neither a key word nor an inflection of one ("moved", "lifters") survives in the mystery prompt.
        leaked = sorted({t for t in tokens for k in KEY_WORDS[name] | {w.lower() for w in declared if len(w) > 2}
                         if t.startswith(k)})
        assert leaked == [], f"{inst.id}: {leaked}"
        assert MYSTERY.foreign_words(task, inst, mystery) == []
        # Numbers and the layout are untouched: the same lines, the same digits.
        assert mystery.count("\n") == plain.count("\n") and re.findall(r"\d+", mystery) == re.findall(r"\d+", plain)


@pytest.mark.parametrize("name", sorted(KEY_WORDS))
def test_reference_in_mystery_words_validates_with_the_plain_cost(name):
    task = get_task(name)
    for inst in sample(name):
        view = VariantTask(task, inst, MYSTERY)
        answer = view.to_variant(inst.reference.answer)
        assert MYSTERY.foreign_words(task, inst, answer) == []
        assert view.to_plain(answer) == inst.reference.answer
        verdict = view.check(inst, f"<<<{answer}>>>")
        assert verdict.valid, f"{inst.id}: {verdict.code} {verdict.message}"
        assert verdict.metrics["cost"] == pytest.approx(inst.reference.cost)
        assert task.check(inst, f"<<<{inst.reference.answer}>>>").metrics["cost"] == verdict.metrics["cost"]


def test_a_plain_spelling_is_not_a_reading_of_a_mystery_answer():
    task = get_task("blocksworld")
    inst = sample("blocksworld")[0]
    view = VariantTask(task, inst, MYSTERY)
    verdict = view.check(inst, f"<<<{inst.reference.answer}>>>")  # "Move B from 3 to 1" in plain words
    assert not verdict.valid and verdict.code == "plain_vocabulary"
    assert view.check(inst, f"<<<{view.to_variant(inst.reference.answer)}>>>").valid


def test_a_wrong_mystery_answer_fails_the_plain_rule():
    task = get_task("blocksworld")
    inst = sample("blocksworld")[0]
    view = VariantTask(task, inst, MYSTERY)
    moves = inst.reference.answer.splitlines()
    verdict = view.check(inst, "<<<" + view.to_variant("\n".join(moves[:-1])) + ">>>")
    assert not verdict.valid and verdict.code == task.check(inst, "<<<" + "\n".join(moves[:-1]) + ">>>").code


def test_vocabulary_is_deterministic_per_instance_and_differs_between_seeds():
    task = get_task("boxnet")
    a, b = sample("boxnet")[:2]
    first = MYSTERY.prompt(task, a)
    _cached.cache_clear()
    assert MYSTERY.prompt(task, a) == first
    assert MYSTERY.lexicon(task, a).words != MYSTERY.lexicon(task, b).words


def test_lexicon_keeps_letter_case_and_plurals_both_ways():
    lex = Lexicon.draw(["box", "Agent", "A"], seed="x", avoid=["move"])
    text = "Boxes and a box; BOX. Agent A moves A to agent."
    mystery = lex.to_mystery(text)
    assert lex.plain_words_in(mystery) == [] and "move" in mystery and " a " in mystery
    assert lex.to_plain(mystery) == text


def test_step_wise_interface_is_refused_under_a_variant():
    task = get_task("blocksworld")
    view = VariantTask(task, sample("blocksworld")[0], MYSTERY)
    with pytest.raises(ValueError, match="step-wise methods"):
        view.legal_actions(view.instance, None)
