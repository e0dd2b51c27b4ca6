"""Answer-text helpers shared by the task parsers: the `<<<...>>>` span, code fences, lenient JSON."""

from __future__ import annotations

import ast
import json
import re
from typing import Any

_SPAN = re.compile(r"<<<(.*?)>>>", re.DOTALL)
_FENCE = re.compile(r"```[a-zA-Z0-9_+-]*\s*\n?(.*?)```", re.DOTALL)


def extract_answer(text: str) -> str:
    """The last `<<<...>>>` span, else the whole text; code fences around or inside are removed."""
    if not isinstance(text, str):
        text = str(text)
    spans = _SPAN.findall(text)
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


def first_json_value(text: str, *, reject_duplicate_keys: bool = False) -> Any:
    """The first JSON (or Python-literal) list or object in `text`, tolerating trailing prose.

    Raises ValueError when none can be read, and DuplicateKey (a ValueError) when asked to
    refuse objects that repeat a key.
    """
    body = extract_answer(text)
    decoder = json.JSONDecoder(object_pairs_hook=_refuse_duplicates if reject_duplicate_keys else None)
    for start, char in enumerate(body):
        if char not in "[{":
            continue
        try:
            value, _end = decoder.raw_decode(body, start)
            return value
        except json.JSONDecodeError:
            pass
        # LLMs often answer with Python literals (single quotes, tuples); accept those too.
        end = _matching_close(body, start)
        if end is not None:
            try:
                return ast.literal_eval(body[start : end + 1])
            except (ValueError, SyntaxError, MemoryError, RecursionError):
                pass
    raise ValueError("no JSON list or object found in the answer")


def _matching_close(text: str, start: int) -> int | None:
    pairs = {"[": "]", "{": "}", "(": ")"}
    stack: list[str] = []
    quote: str | None = None
    for i in range(start, len(text)):
        c = text[i]
        if quote:
            if c == "\\":
                continue
            if c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c in pairs:
            stack.append(pairs[c])
        elif stack and c == stack[-1]:
            stack.pop()
            if not stack:
                return i
    return None
