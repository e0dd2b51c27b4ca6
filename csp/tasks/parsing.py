"""Answer-text helpers shared by the task parsers: the `<<<...>>>` span, code fences, JSON or Python literals.

Every helper is total over `str`: deep nesting, huge text, NUL bytes, lone surrogates (invalid
UTF-8 decoded with `surrogateescape`) and escape sequences end in a ValueError (or a result),
never in another exception, so each task turns them into a `malformed` verdict.

How the answer is found (one deterministic rule for every task):
1. The answer span is the last `<<<...>>>` span that holds a digit or a bracket. Spans of plain
   words are prose that mentions the markers ("wrapped in <<< and >>>", "<<<answer>>>") and are
   passed over; a span never contains `<<<` (the innermost opening marker before `>>>` counts).
   Without such a span the whole text is the answer.
2. Inside the answer, the last fenced code block (```...```) wins over the text around it.
3. `first_json_value` then reads the first top-level JSON (or Python-literal) list/object the
   task accepts (`accept`), so brackets in prose before the answer (`[1, 1.05]`) are passed over;
   values nested in a value already read are never candidates of their own.
"""

from __future__ import annotations

import ast
import json
import re
import unicodedata
from collections.abc import Callable
from typing import Any

MAX_ANSWER_CHARS = 1_000_000  # far above any plan; longer text is refused before any parsing
MAX_DEPTH = 64  # nesting deeper than any answer format; deeper values are refused, not recursed into
_SCAN_BUDGET = 5_000_000  # characters scanned for candidate values, so adversarial text stays cheap
MAX_CANDIDATES = 1_000  # opening brackets tried as the start of a value; an answer comes far sooner

_SPAN = re.compile(r"<<<((?:(?!<<<).)*?)>>>", re.DOTALL)
_FENCE = re.compile(r"```[a-zA-Z0-9_+-]*[ \t]*\n?(.*?)```", re.DOTALL)
_ANSWER_LIKE = re.compile(r"[\d\[\]{}()]")


class AnswerTooLong(ValueError):
    """The answer text is longer than any plan could be."""


def canonical_text(text: str) -> str:
    """NFKC form (full-width digits, letters and commas become ASCII), so spellings read alike."""
    return unicodedata.normalize("NFKC", text)


_INT_DIGITS = 18  # more significant digits than any grid, stack or box number; int() refuses > 4300


def read_int(digits: str) -> int:
    """An optionally signed ASCII decimal integer, exact up to 18 significant digits.

    Longer magnitudes are read as +-10**18 (outside every grid and stack range), so a huge
    number is judged like any other out-of-range number instead of raising in `int()`.
    """
    sign = -1 if digits.startswith("-") else 1
    body = digits.lstrip("+-").lstrip("0") or "0"
    return sign * 10**_INT_DIGITS if len(body) > _INT_DIGITS else sign * int(body)


def answer_spans(text: str) -> list[str]:
    """The contents of every `<<<...>>>` span, innermost-opening, in order of appearance."""
    return _SPAN.findall(text)


def extract_answer(text: str) -> str:
    """The answer part of a response (see the module docstring); raises AnswerTooLong."""
    if not isinstance(text, str):
        text = str(text)
    if len(text) > MAX_ANSWER_CHARS:
        raise AnswerTooLong(f"the answer has {len(text)} characters, more than {MAX_ANSWER_CHARS}")
    spans = [s for s in answer_spans(text) if _ANSWER_LIKE.search(s)]
    body = spans[-1] if spans else text
    fences = _FENCE.findall(body)
    if fences:
        body = fences[-1]
    return body.strip().strip("`").strip()


class DuplicateKey(ValueError):
    """An object in the answer repeats a key (plain JSON would silently keep the last value)."""

    def __init__(self, key: str):
        super().__init__(key)
        self.key = key


def _refuse_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    seen: set[str] = set()
    for key, _value in pairs:
        if key in seen:
            raise DuplicateKey(key)
        seen.add(key)
    return dict(pairs)


def read_literal(text: str, *, reject_duplicate_keys: bool = False) -> Any:
    """A Python literal; repeated dict keys raise DuplicateKey when asked. Raises ValueError only."""
    try:
        tree = ast.parse(text.lstrip(" \t"), mode="eval")
        if reject_duplicate_keys:
            for node in ast.walk(tree):
                if isinstance(node, ast.Dict):
                    seen: list[Any] = []
                    for key in node.keys:
                        value = ast.literal_eval(key) if key is not None else None
                        if value in seen:
                            raise DuplicateKey(str(value))
                        seen.append(value)
        return ast.literal_eval(tree)
    except DuplicateKey:
        raise
    except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError, AttributeError) as exc:
        raise ValueError(f"not a literal: {type(exc).__name__}") from None


def first_json_value(text: str, *, reject_duplicate_keys: bool = False,
                     accept: Callable[[Any], bool] | None = None) -> Any:
    """The first JSON (or Python-literal) list or object in the answer that `accept` takes.

    When no value is accepted, the first value read is returned (so the task reports what is
    wrong with it). Raises ValueError when none can be read, and DuplicateKey (a ValueError)
    when asked to refuse objects that repeat a key.
    """
    decoder = json.JSONDecoder(object_pairs_hook=_refuse_duplicates if reject_duplicate_keys else None)

    def read(candidate: str) -> Any:
        try:
            return decoder.decode(candidate)
        except DuplicateKey:
            raise
        except (ValueError, RecursionError, MemoryError):
            # LLMs often answer with Python literals (single quotes, tuples); read those too.
            return read_literal(candidate, reject_duplicate_keys=reject_duplicate_keys)

    return first_value(extract_answer(text), read, accept)


def first_value(body: str, read: Callable[[str], Any], accept: Callable[[Any], bool] | None = None) -> Any:
    """The first top-level bracketed value of `body` that `read` reads and `accept` takes.

    `read` gets the text of one candidate from `[` or `{` to its matching bracket and raises
    ValueError when it cannot read it; a DuplicateKey it raises is passed on.
    """
    first: list[Any] = []
    budget = [_SCAN_BUDGET]
    tried = 0
    resume = 0  # a value read is judged whole: the lists and objects inside it are no candidates
    for start, char in enumerate(body):
        if char not in "[{" or start < resume:
            continue
        tried += 1
        if tried > MAX_CANDIDATES:
            break
        end = _matching_close(body, start, budget)
        if end is None:
            if budget[0] <= 0:
                break
            continue
        try:
            value = _read_spaced(read, body[start : end + 1])
        except DuplicateKey:
            raise
        except (ValueError, RecursionError, MemoryError):
            continue
        resume = end + 1
        if accept is None or _accepts(accept, value):
            return value
        if not first:
            first.append(value)
    if first:
        return first[0]
    raise ValueError("no JSON list or object found in the answer")


# Unicode space separators (category Zs but the ASCII space): neither JSON nor Python reads them
# between tokens; inside a string every task's reading maps them to a space anyway (NFKC).
_SPACES = str.maketrans(dict.fromkeys([0xA0, 0x1680, *range(0x2000, 0x200B), 0x202F, 0x205F, 0x3000], " "))


def _read_spaced(read: Callable[[str], Any], candidate: str) -> Any:
    """`read(candidate)`; when that fails, once more with Unicode spaces written as ASCII spaces."""
    try:
        return read(candidate)
    except DuplicateKey:
        raise
    except (ValueError, RecursionError, MemoryError):
        spaced = candidate.translate(_SPACES)
        if spaced == candidate:
            raise
        return read(spaced)


def bracket_groups(body: str, opening: str = "[") -> int:
    """How many top-level bracketed groups starting with one of `opening` the text holds (quotes
    respected; groups inside a group are not counted; an unclosed group counts as one)."""
    count, resume, budget = 0, 0, [_SCAN_BUDGET]
    for start, char in enumerate(body):
        if char not in opening or start < resume:
            continue
        count += 1
        end = _matching_close(body, start, budget)
        if end is None:
            break
        resume = end + 1
    return count


def _accepts(accept: Callable[[Any], bool], value: Any) -> bool:
    try:
        return bool(accept(value))
    except Exception:  # a shape test that trips over an odd value simply does not accept it
        return False


def _matching_close(text: str, start: int, budget: list[int]) -> int | None:
    """Index of the bracket closing the one at `start` (quotes respected), or None.

    None also when nesting exceeds MAX_DEPTH or the shared scan budget runs out.
    """
    pairs = {"[": "]", "{": "}", "(": ")"}
    stack: list[str] = []
    quote: str | None = None
    escaped = False
    i = start
    n = len(text)
    while i < n:
        budget[0] -= 1
        if budget[0] <= 0:
            return None
        c = text[i]
        if quote:
            if escaped:
                escaped = False
            elif c == "\\":
                escaped = True
            elif c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c in pairs:
            stack.append(pairs[c])
            if len(stack) > MAX_DEPTH:
                return None
        elif stack and c == stack[-1]:
            stack.pop()
            if not stack:
                return i
        i += 1
    return None
