"""A loopback responder that keeps the CSP loop going for every round: the oracle's answers, SteerLLM's decision always `continue`."""

from __future__ import annotations

import re
from typing import Any

from csp.lm.cache import question_turn, stable_prefix_end
from csp.testing.fake_openai import Reply, Responder

_DECISION = re.compile(r"(\[\[ ## decision ## \]\]\s*)(\w+)")


def _text(content: Any) -> str:
    if isinstance(content, list):
        return "".join(part.get("text", "") for part in content if isinstance(part, dict))
    return content or ""


def as_one_turn(body: dict[str, Any]) -> dict[str, Any]:
    """The request as the oracle reads it: a conversation's later turn (`method.history=append`) carries only what
    its round adds, so the question of the conversation's first turn is put before it (what was sent is unchanged)."""
    messages = [{**m, "content": _text(m.get("content"))} for m in body.get("messages", [])]
    asked = question_turn(messages)
    last = max((i for i, m in enumerate(messages) if m.get("role") == "user"), default=None)
    if asked is None or last is None or asked == last:
        return body
    question = messages[asked]["content"][: stable_prefix_end(messages[asked]["content"])]
    messages[last] = {**messages[last], "content": question + messages[last]["content"]}
    return {**body, "messages": messages}


def always_continue(responder: Responder) -> Responder:
    """`responder`, reading conversations as one turn, with every steering decision turned into `continue`,
    so a run makes all its rounds."""

    def respond(body: dict[str, Any]) -> Reply:
        reply = responder(as_one_turn(body))
        reply.content = _DECISION.sub(r"\1continue", reply.content)
        return reply

    return respond
