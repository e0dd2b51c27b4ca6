"""`paper` scoring: re-statements of the released checkers (benchmark/run_*_RoboSteer_test.py).

Each module has `check(instance, text) -> Verdict` and judges the raw response text exactly as
the released script does, answer extraction included. Facts carried over from the released code:

- Extraction (`extract_and_check` in generation_models.py): the *last* `<<<(.*?)>>>` match of the
  response, or, when there is none, GPT-4o is asked to re-extract the answer. `reextract` stands
  in for that call deterministically: the whole response, stripped, is the re-extracted answer
  (what GPT-4o is told to return when the text "is already the pure answer"). One deliberate
  difference: the released prompt also asks GPT-4o to add the markers, which the released
  Blocksworld, BoxNet and BoxLift checkers then cannot read, so there an answer without any span
  fails whatever GPT-4o extracts; here a bare answer is judged by the released rules instead.
  Gridworld's verdict never uses the extraction (it reads the response itself).
- Inputs on which the released checker raises an uncaught exception (the whole evaluation would
  stop) fail here with the code `published_crash`.
- Text longer than `MAX_ANSWER_CHARS` fails as `malformed` before any reading.
"""

from __future__ import annotations

import re

from csp.tasks.base import Verdict
from csp.tasks.parsing import MAX_ANSWER_CHARS

CRASH = "published_crash"
_SPAN = re.compile(r"<<<(.*?)>>>", re.DOTALL)


def reextract(text: str) -> str:
    """The deterministic stand-in for the GPT-4o re-extraction: the response itself, stripped."""
    return text.strip()


def spans(text: str) -> list[str]:
    """`_SPAN.findall(text)` (the released `re.findall(r'<<<(.*?)>>>', ..., re.DOTALL)`) in linear time.

    The regex retries from every `<<<` and scans to the end each time, so text of many unclosed
    `<<<` took minutes; the first `>>>` after the first `<<<` ends each match, as the lazy `.*?` does.
    """
    found: list[str] = []
    pos = 0
    while (start := text.find("<<<", pos)) >= 0:
        end = text.find(">>>", start + 3)
        if end < 0:
            break  # no `>>>` after this `<<<`, so none after any later one either
        found.append(text[start + 3 : end])
        pos = end + 3
    return found


def extracted(text: str) -> str:
    """What the released `extract_and_check` yields, re-extraction included."""
    matches = spans(text)
    return matches[-1] if matches else reextract(text)


def first_span(text: str) -> str | None:
    """The first `<<<...>>>` match, stripped, as the Gridworld and BoxNet-v2 scripts take it."""
    matches = spans(text)
    return matches[0].strip() if matches else None


def too_long(text: str) -> Verdict | None:
    """A failed verdict for text no plan could need, else None."""
    if len(text) > MAX_ANSWER_CHARS:
        return Verdict.fail("malformed", f"the answer has {len(text)} characters, more than {MAX_ANSWER_CHARS}")
    return None


def crash(what: str) -> Verdict:
    return Verdict.fail(CRASH, f"the published checker raises on this answer ({what}); it is failed here")
