"""What a provider's prompt cache would serve of a run's requests: the prefixes each request offers for caching,
and the input tokens a cache holding every earlier request's prefixes would answer (requests as captured on the
wire, or as an estimate builds them).

Anthropic caches the prefix ending at each `cache_control` breakpoint a request marks; OpenAI caches any long
enough prefix by itself, so its requests are cut where csp's stable parts end (after the system prompt and after
the question, csp.lm.cache). A prefix is counted only from the provider's minimum cacheable length on.
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Callable
from typing import Any, Literal

from pydantic import BaseModel, Field

from csp.lm.cache import stable_prefix_end

Protocol = Literal["anthropic", "openai"]

# The shortest prefix either provider caches, in tokens (Claude Sonnet and Opus, OpenAI's GPT-4o family).
MIN_CACHEABLE_TOKENS = 1024

# A role as its signature's first output field names it on the wire.
ROLE_BY_OUTPUT = {"program": "task", "check_program": "check", "decision": "steer", "answer": "task"}

TokenCounter = Callable[[str], int]


class Prefix(BaseModel):
    """One cacheable prefix of a request: its bytes as sent, and its length in tokens."""

    wire: str = Field(description="the request's content up to this breakpoint, serialised as sent")
    tokens: int


class WireCall(BaseModel):
    """One captured request: its role, instance and round, input tokens, and the prefixes it offers for caching."""

    role: str
    question: str = Field(description="the stable part of its last user message: the instance's question")
    round: int = Field(description="1 for the role's first call on this instance")
    input_tokens: int
    prefixes: list[Prefix]
    cached_tokens: int = 0
    written_tokens: int = Field(default=0, description="tokens this request adds to the cache (Anthropic charges "
                                "them at its cache-write price)")


class CacheShare(BaseModel):
    """The share of input tokens a prompt cache would serve, over all calls and over rounds 2 and later."""

    calls: int
    input_tokens: int
    cached_tokens: int
    later_input_tokens: int = Field(description="input tokens of calls in rounds 2 and later")
    later_cached_tokens: int

    @property
    def share(self) -> float:
        return self.cached_tokens / self.input_tokens if self.input_tokens else 0.0

    @property
    def later_share(self) -> float:
        return self.later_cached_tokens / self.later_input_tokens if self.later_input_tokens else 0.0


def _text(content: Any) -> str:
    if isinstance(content, list):
        return "".join(part.get("text", "") for part in content if isinstance(part, dict))
    return content or ""


def _segments(body: dict[str, Any], protocol: Protocol) -> list[tuple[Any, bool]]:
    """The request's content in wire order, each piece with whether a prefix may end after it."""
    out: list[tuple[Any, bool]] = []
    if protocol == "anthropic":
        system = body.get("system")
        blocks = system if isinstance(system, list) else [{"type": "text", "text": system}] if system else []
        out += [(block, "cache_control" in block) for block in blocks]
        for message in body.get("messages", []):
            content = message.get("content")
            parts = content if isinstance(content, list) else [{"type": "text", "text": content or ""}]
            out += [((message.get("role"), part), "cache_control" in part) for part in parts]
        return out
    messages = body.get("messages", [])
    last_user = max((i for i, m in enumerate(messages) if m.get("role") == "user"), default=-1)
    for i, message in enumerate(messages):
        text = _text(message.get("content"))
        if message.get("role") == "system":
            out.append(((message.get("role"), text), True))
        elif i == last_user and stable_prefix_end(text):
            end = stable_prefix_end(text)
            out += [((message.get("role"), text[:end]), True), ((message.get("role"), text[end:]), False)]
        else:
            out.append(((message.get("role"), text), False))
    return out


def _piece_text(piece: Any) -> str:
    block = piece[1] if isinstance(piece, tuple) else piece
    return block if isinstance(block, str) else _text([block]) if isinstance(block, dict) else ""


def _role(body: dict[str, Any], protocol: Protocol) -> str:
    system = _text(body.get("system")) if protocol == "anthropic" else "".join(
        _text(m.get("content")) for m in body.get("messages", []) if m.get("role") == "system")
    marker = "Your output fields are:\n1. `"
    start = system.find(marker)
    field = system[start + len(marker):].split("`", 1)[0] if start >= 0 else ""
    return ROLE_BY_OUTPUT.get(field, field or "unknown")


def wire_call(body: dict[str, Any], protocol: Protocol, count: TokenCounter) -> WireCall:
    """One captured request's role, question, input tokens and cacheable prefixes (round still unset)."""
    segments = _segments(body, protocol)
    prefixes: list[Prefix] = []
    text = ""
    for i, (piece, ends) in enumerate(segments):
        text += _piece_text(piece)
        if ends:
            prefixes.append(Prefix(wire=json.dumps([p for p, _ in segments[: i + 1]], sort_keys=True),
                                   tokens=count(text)))
    users = [m for m in body.get("messages", []) if m.get("role") == "user"]
    last = _text(users[-1].get("content")) if users else ""
    return WireCall(role=_role(body, protocol), question=last[: stable_prefix_end(last)], round=0,
                    input_tokens=count(text), prefixes=prefixes)


def replay(bodies: list[dict[str, Any]], protocol: Protocol, count: TokenCounter,
           min_tokens: int = MIN_CACHEABLE_TOKENS) -> list[WireCall]:
    """The requests in the order sent, each with its round and the tokens a cache of every earlier prefix serves."""
    seen: set[str] = set()
    rounds: Counter[tuple[str, str]] = Counter()
    calls = []
    for body in bodies:
        call = wire_call(body, protocol, count)
        rounds[(call.role, call.question)] += 1
        call.round = rounds[(call.role, call.question)]
        eligible = [p for p in call.prefixes if p.tokens >= min_tokens]
        call.cached_tokens = max((p.tokens for p in eligible if p.wire in seen), default=0)
        call.written_tokens = max(max((p.tokens for p in eligible if p.wire not in seen), default=0) - call.cached_tokens, 0)
        seen.update(p.wire for p in eligible)
        calls.append(call)
    return calls


def body_of(messages: list[dict[str, Any]], protocol: Protocol) -> dict[str, Any]:
    """A request body as the protocol sends chat messages: Anthropic takes the system prompt apart, with its
    breakpoints (csp.lm.cache); OpenAI sends the messages as they are."""
    if protocol == "openai":
        return {"messages": messages}
    from csp.lm.cache import with_breakpoints

    marked = with_breakpoints(messages)
    system = [block for m in marked if m.get("role") == "system" for block in
              (m["content"] if isinstance(m["content"], list) else [{"type": "text", "text": m["content"]}])]
    return {"system": system, "messages": [m for m in marked if m.get("role") != "system"]}


def cache_share(calls: list[WireCall]) -> CacheShare:
    """The cacheable share over replayed calls."""
    later = [c for c in calls if c.round >= 2]
    return CacheShare(calls=len(calls), input_tokens=sum(c.input_tokens for c in calls),
                      cached_tokens=sum(c.cached_tokens for c in calls),
                      later_input_tokens=sum(c.input_tokens for c in later),
                      later_cached_tokens=sum(c.cached_tokens for c in later))
