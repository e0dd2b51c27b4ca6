"""BoxLift's answer text: `Step k:` lines read into assignments, and assignments written back as such lines."""

from __future__ import annotations

import ast
import re
from decimal import Decimal, InvalidOperation
from typing import Any

from csp.tasks.base import ParseError
from csp.tasks.boxlift.models import Assignment, BoxLiftPlan, LiftStep
from csp.tasks.parsing import bracket_groups, canonical_text, extract_answer, first_json_value

_STEP = re.compile(r"step\s*(\d+)\s*:", re.IGNORECASE)
_UNMARKED_STEP = re.compile(r"\bstep\s*\d", re.IGNORECASE)
_FLOAT = re.compile(r"(?<![\w.])(?:\d+\.\d*|\.\d+|\d+(?=[eE]))(?:[eE][+-]?\d+)?")


def read_plan(text: str) -> BoxLiftPlan | ParseError:
    """The steps of an answer, each read on its own (an unreadable step is kept with its reason)."""
    try:
        body = canonical_text(extract_answer(text))
        marks = list(_STEP.finditer(body))
        if not marks:
            return ParseError(message="no 'Step k: [...]' line found in the answer")
        steps = []
        for mark, nxt in zip(marks, [*marks[1:], None], strict=True):
            raw = body[mark.end() : nxt.start() if nxt else len(body)].strip()
            steps.append(parse_step(raw))
        return BoxLiftPlan(steps=steps)
    except Exception as exc:  # a parser turns any text into a verdict
        return ParseError(message=f"unreadable answer: {type(exc).__name__}: {str(exc)[:80]}")


def parse_step(raw: str) -> LiftStep:
    """A step's assignment list from its text; errors are kept on the step, never raised."""
    value: Any = None
    body = raw.rstrip().rstrip(",;.").rstrip()  # a separator after the step's list is not part of it
    try:
        value = ast.literal_eval(body)
    except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
        # Prose around the list is read past, but not a second list or a step label without its
        # colon: reading only the first would drop lifts ("Step 3 [(30, [1])]" vanished into step 2).
        if bracket_groups(body) > 1 or _UNMARKED_STEP.search(body):
            return LiftStep(raw=raw, error="more than one list, or a step label without ':', in this step")
        try:
            value = first_json_value(body)
        except Exception:
            return LiftStep(raw=raw, error="no readable list of (weight, [lifters]) pairs")
    # A lone pair such as `(50, [0, 1])` is one assignment, not a list of two.
    if isinstance(value, tuple) and len(value) == 2 and _is_int(value[0]):
        value = [value]
    if not isinstance(value, (list, tuple)):
        return LiftStep(raw=raw, error="expected a list of (weight, [lifters]) pairs")
    assignments = []
    for item in value:
        if not (isinstance(item, (list, tuple)) and len(item) == 2):
            return LiftStep(raw=raw, error=f"{item!r} is not a (weight, [lifters]) pair")
        weight, lifters = item
        if isinstance(weight, float) and weight.is_integer() and not _rounded_float(body):
            weight = int(weight)  # `72.0` is a spelling of the box of 72
        if not _is_int(weight):
            exact = " (as written it is not exactly one)" if isinstance(weight, float) and weight.is_integer() else ""
            return LiftStep(raw=raw, error=f"box weight {weight!r} is not an integer{exact}")
        if not isinstance(lifters, (list, tuple)) or not all(_is_int(j) for j in lifters):
            return LiftStep(raw=raw, error=f"lifters {lifters!r} is not a list of integer indices")
        assignments.append(Assignment(weight=weight, lifters=list(lifters)))
    return LiftStep(assignments=assignments, raw=raw)


def _rounded_float(text: str) -> bool:
    """Whether a float numeral of the text is not exactly its float value (`72.00000000000000001`
    reads as 72.0, but it is no spelling of the box of 72)."""
    for match in _FLOAT.finditer(text):
        try:
            if Decimal(match[0]) != Decimal(float(match[0])):
                return True
        except (InvalidOperation, OverflowError, ValueError):
            return True
    return False


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def format_assignments(pairs: list[tuple[int, list[int]]]) -> str:
    return "[" + ", ".join(f"({w}, {list(ls)})" for w, ls in pairs) + "]"


def format_steps(steps: list[list[tuple[int, list[int]]]]) -> str:
    return "\n".join(f"Step {k}: {format_assignments(s)}" for k, s in enumerate(steps, start=1))
