"""Provider prompt caching: where a role's prompt stops being the same from call to call, marked for the provider.

DSPy's chat adapter writes a role's prompt as a system message (the signature's instructions, the same for every
call of the role) and a user message whose first field is the question (the same in every round of one
instance), followed by what changes per round (guidance, earlier rounds, the answer under check). Anthropic
caches a prefix only where the request marks it (`cache_control` breakpoints, at most four per request); two
are placed here: after the instructions, shared by every instance, and after the question, shared by every
round. OpenAI caches any long enough prefix by itself, so the only thing needed there is the order, which the
adapter already gives: stable fields first.
"""

from __future__ import annotations

import re
from typing import Any

# Anthropic's ephemeral cache (five minutes, refreshed on every hit): the only kind LiteLLM passes through.
BREAKPOINT: dict[str, str] = {"type": "ephemeral"}

# The fields that stay the same in every round of one instance; the first field after them starts what changes.
STABLE_FIELDS = ("question",)
_FIELD_HEADER = re.compile(r"\[\[ ## (\w+) ## \]\]")

# Providers whose protocol places breakpoints in the request; the others cache prefixes by themselves.
MARKED_PROVIDERS = frozenset({"anthropic"})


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


def _text_of(message: dict[str, Any]) -> str | None:
    content = message.get("content")
    return content if isinstance(content, str) else None


def _block(text: str, *, mark: bool) -> dict[str, Any]:
    block: dict[str, Any] = {"type": "text", "text": text}
    if mark:
        block["cache_control"] = dict(BREAKPOINT)
    return block


def with_breakpoints(messages: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The messages with a breakpoint after the system prompt and after the last user message's stable fields.

    Text is only split, never changed: the concatenated text of every message is what it was. Messages already
    in content blocks (images, earlier marking) are left as they are."""
    out = [dict(m) for m in messages]
    for message in out:
        text = _text_of(message)
        if message.get("role") == "system" and text:
            message["content"] = [_block(text, mark=True)]
            break
    users = [m for m in out if m.get("role") == "user"]
    last = users[-1] if users else None
    text = _text_of(last) if last is not None else None
    if last is not None and text:
        end = stable_prefix_end(text)
        if end:
            blocks = [_block(text[:end], mark=True)]
            if text[end:]:
                blocks.append(_block(text[end:], mark=False))
            last["content"] = blocks
    return out


def marks_breakpoints(provider: str | None) -> bool:
    """Whether requests to this provider carry cache breakpoints."""
    return provider in MARKED_PROVIDERS
