"""BoxNet's answer text: the first list of objects in it, each object's (key, value) pairs in order, duplicate keys kept."""

from __future__ import annotations

import ast
import json
from typing import Any

from csp.tasks.base import ParseError
from csp.tasks.parsing import extract_answer, first_value


class Pairs(list):
    """A JSON object read as its (key, value) pairs in order, duplicate keys kept."""


def _from_ast(node: ast.AST) -> Any:
    if isinstance(node, ast.Constant):
        return node.value
    if isinstance(node, ast.List | ast.Tuple):
        return [_from_ast(n) for n in node.elts]
    if isinstance(node, ast.Dict):
        keys = [k for k in node.keys if k is not None]  # a None key is a `**` unpacking
        if len(keys) != len(node.keys):
            raise ValueError("dict unpacking is not a literal")
        return Pairs((_from_ast(k), _from_ast(v)) for k, v in zip(keys, node.values, strict=True))
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub | ast.UAdd):
        value = _from_ast(node.operand)
        if isinstance(value, int | float) and not isinstance(value, bool):
            return -value if isinstance(node.op, ast.USub) else value
    raise ValueError("not a literal")


_DECODER = json.JSONDecoder(object_pairs_hook=Pairs)


def _read_pairs(candidate: str) -> Any:
    """One JSON or Python-literal value, objects as `Pairs`; raises ValueError."""
    try:
        return _DECODER.decode(candidate)
    except (ValueError, RecursionError, MemoryError):
        pass
    # Python literals (single quotes) are common in LLM answers.
    try:
        return _from_ast(ast.parse(candidate.lstrip(" \t"), mode="eval").body)
    except (SyntaxError, ValueError, TypeError, MemoryError, RecursionError) as exc:
        raise ValueError(f"not a literal: {type(exc).__name__}") from None


def _is_steps(value: Any) -> bool:
    return isinstance(value, list) and not isinstance(value, Pairs) and all(isinstance(v, Pairs) for v in value)


def load_pairs(text: str) -> Any:
    """The first JSON (or Python-literal) list of objects in the answer, objects as `Pairs`.

    Falls back to the first list or object read; raises ValueError when none can be read.
    """
    return first_value(extract_answer(text), _read_pairs, _is_steps)


def read_steps(text: str, what: str) -> list[list[tuple[str, str]]] | ParseError:
    """The answer as a list of objects of string keys and values, pairs kept in order."""
    try:
        value = load_pairs(text)
    except Exception as exc:  # a parser turns any text into a verdict
        return ParseError(message=f"unreadable answer: {str(exc)[:120] or type(exc).__name__}")
    if isinstance(value, Pairs) or not isinstance(value, list):
        return ParseError(message=f"the answer must be a JSON list of {what}")
    steps: list[list[tuple[str, str]]] = []
    for i, step in enumerate(value):
        if not isinstance(step, Pairs):
            return ParseError(message=f"entry {i} of the list is not a JSON object")
        for key, val in step:
            if not isinstance(key, str) or not isinstance(val, str):
                return ParseError(message=f"entry {i}: keys and values must be strings, got {key!r}: {val!r}")
        steps.append([(k, v) for k, v in step])
    return steps
