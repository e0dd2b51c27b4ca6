"""Provider prompt caching: where a role's prompt stops being the same from call to call, marked for the provider.

DSPy's chat adapter writes a role's prompt as a system message (the signature's instructions, the same for every
call of the role) and a user message whose first field is the question (the same in every round of one
instance), followed by what changes per round. A role may instead hold one conversation per instance
(`method.history=append`): each round's request is the previous round's request followed by the role's reply
and the new round's material, so the whole previous request is a prefix of the next one.

Anthropic caches a prefix only where the request marks it (`cache_control` breakpoints, at most four per
request, matched by content: a marker moving on to a later block does not change the prefix before it). They
are placed after the instructions, shared by every instance; after the question, shared by every round; and,
in a conversation, at the end of the previous round's request (read) and at the end of this one (written for
the next round). OpenAI caches any long enough prefix by itself, so the only thing needed there is the order,
which the adapter already gives: stable fields first, earlier rounds before later ones.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Any

# Anthropic's ephemeral cache (five minutes, refreshed on every hit): the only kind LiteLLM passes through.
BREAKPOINT: dict[str, str] = {"type": "ephemeral"}
MAX_BREAKPOINTS = 4  # Anthropic refuses a request with more

# The fields that stay the same in every round of one instance; the first field after them starts what changes.
STABLE_FIELDS = ("question",)
_FIELD_HEADER = re.compile(r"^\[\[ ## (\w+) ## \]\]", re.MULTILINE)  # at a line start: the reply reminder names fields too

# Providers whose protocol places breakpoints in the request; the others cache prefixes by themselves.
MARKED_PROVIDERS = frozenset({"anthropic"})

# Set while a method asks in a conversation that its next round extends (csp.methods.csp, history=append).
_EXTENDED: ContextVar[bool] = ContextVar("csp_prompt_extended", default=False)


@contextmanager
def extended_conversation() -> Iterator[None]:
    """Calls made inside are conversations the next round extends: their end is marked for caching too."""
    token = _EXTENDED.set(True)
    try:
        yield
    finally:
        _EXTENDED.reset(token)


def extending() -> bool:
    """Whether the call being made is a conversation the next round extends."""
    return _EXTENDED.get()


def stable_prefix_end(text: str) -> int:
    """Where the stable part of a user message ends: at the first field header after the stable fields
    (the whole text when every field is stable, 0 when it does not start with a stable field)."""
    headers = list(_FIELD_HEADER.finditer(text))
    if not headers or headers[0].group(1) not in STABLE_FIELDS:
        return 0
    for header in headers:
        if header.group(1) not in STABLE_FIELDS:
            return header.start()
    return len(text)


def question_turn(messages: list[dict[str, Any]]) -> int | None:
    """The index of the user message that holds the instance's question: the last one starting with it
    (earlier ones are few-shot demos; a conversation's later turns carry only what each round adds)."""
    found = None
    for i, message in enumerate(messages):
        text = _text_of(message)
        if message.get("role") == "user" and text and stable_prefix_end(text):
            found = i
    return found


def _text_of(message: dict[str, Any]) -> str | None:
    content = message.get("content")
    return content if isinstance(content, str) else None


def _block(text: str, *, mark: bool) -> dict[str, Any]:
    block: dict[str, Any] = {"type": "text", "text": text}
    if mark:
        block["cache_control"] = dict(BREAKPOINT)
    return block


def with_breakpoints(messages: list[dict[str, Any]], *, extends: bool | None = None) -> list[dict[str, Any]]:
    """The messages with a breakpoint after the system prompt and after the question; in a conversation, also
    at the end of the previous round's request; and at the end of this one when the next round extends it
    (`extends`, by default what `extended_conversation` says).

    Text is only split, never changed: the concatenated text of every message is what it was. Messages already
    in content blocks (images, earlier marking) are left as they are."""
    extends = extending() if extends is None else extends
    out = [dict(m) for m in messages]
    for message in out:
        text = _text_of(message)
        if message.get("role") == "system" and text:
            message["content"] = [_block(text, mark=True)]
            break
    asked = question_turn(out)
    if asked is not None:
        text = _text_of(out[asked]) or ""
        end = stable_prefix_end(text)
        out[asked]["content"] = [_block(text[:end], mark=True)] + ([_block(text[end:], mark=False)] if text[end:] else [])
    turns = [i for i, m in enumerate(out) if m.get("role") == "user" and i >= asked] if asked is not None else []
    # In a conversation the previous round's request ended at the user turn before the last: read there.
    for i in turns[-2:-1] + (turns[-1:] if extends else []):
        if i == asked or _text_of(out[i]):
            _mark_end(out[i])
    return out


def _mark_end(message: dict[str, Any]) -> None:
    """A breakpoint at the end of a plain text message, or of the question turn this module split into blocks."""
    text = _text_of(message)
    content = message.get("content")
    if text:
        message["content"] = [_block(text, mark=True)]
    elif isinstance(content, list) and content and all(b.get("type") == "text" for b in content):
        message["content"] = [*content[:-1], {**content[-1], "cache_control": dict(BREAKPOINT)}]


def breakpoints(messages: list[dict[str, Any]]) -> int:
    """How many breakpoints the messages carry."""
    blocks = [b for m in messages if isinstance(m.get("content"), list) for b in m["content"]]
    return sum(1 for block in blocks if isinstance(block, dict) and "cache_control" in block)


def marks_breakpoints(provider: str | None) -> bool:
    """Whether requests to this provider carry cache breakpoints."""
    return provider in MARKED_PROVIDERS
