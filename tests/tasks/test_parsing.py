"""The shared answer reader: which span is the answer, which value in it, repeated keys, hostile text."""

from __future__ import annotations

import pytest

from csp.tasks.parsing import MAX_ANSWER_CHARS, DuplicateKey, extract_answer, first_json_value


@pytest.mark.parametrize(("text", "body"), [
    ("<<<[1]>>>", "[1]"),
    ("no markers at all", "no markers at all"),
    ("<<<[1]>>> then <<<[2]>>>", "[2]"),  # the last answer span
    ("<<<[1]>>>\nI wrapped it in <<< and >>> as asked.", "[1]"),  # a mention of the markers is prose
    ("Use <<<answer>>> as the format: <<<[1]>>>", "[1]"),
    ("a <<< b <<<[3]>>>", "[3]"),  # the innermost opening marker counts
    ("<<<```json\n[4]\n```>>>", "[4]"),
    ("```\n[5]\n```", "[5]"),
])
def test_the_answer_is_the_last_span_that_holds_an_answer(text, body):
    assert extract_answer(text) == body


def test_prose_brackets_before_the_answer_are_passed_over():
    text = "Costs [1, 1.05] and {x} aside, the plan is {\"r1\": [[0, 0, 0]]}"
    assert first_json_value(text, accept=lambda v: isinstance(v, dict)) == {"r1": [[0, 0, 0]]}
    assert first_json_value(text) == [1, 1.05]  # without a shape, the first value
    assert first_json_value("[[1], 2]", accept=lambda v: v == [1]) == [[1], 2]  # nested values are no candidates


@pytest.mark.parametrize("text", ['{"a": 1, "a": 2}', "{'a': 1, 'a': 2}", "[{'b': {'a': 1, 'a': 2}}]"])
def test_repeated_keys_are_refused_in_every_notation(text):
    with pytest.raises(DuplicateKey):
        first_json_value(text, reject_duplicate_keys=True)
    assert first_json_value(text) is not None  # read (last value kept) when not asked to refuse


@pytest.mark.parametrize("text", [
    "<<<" + "[" * 3000 + ">>>", "[" * 100_000, "{" * 50_000 + "}" * 50_000, "[\x00]", "['\udcff']",
    "\x1b[31m[\x1b[0m", "x" * (MAX_ANSWER_CHARS + 1), "[" + "'" * 10_000,
])
def test_hostile_text_raises_value_error_only(text):
    with pytest.raises(ValueError):
        first_json_value(text)
