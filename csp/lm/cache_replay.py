"""What a provider's prompt cache would serve of a run's requests: the prefixes each request offers for caching,
and the input tokens a cache holding every earlier request's prefixes would answer (requests as captured on the
wire, or as an estimate builds them).

Anthropic caches the prefix ending at each `cache_control` breakpoint a request marks, known by its content (the
markers themselves aside, since a conversation's marker moves on to its newest turn); OpenAI caches any long
enough prefix by itself, so its requests are cut where csp's stable parts end (after the system prompt and after
the question, csp.lm.cache), after every earlier turn of a conversation, and at the request's end when a later
request extends it (a conversation's next round; an identical repeat, which the oracle's same answer in every
round makes and a model's would not, is not counted). A prefix is counted only from the provider's minimum
cacheable length on.
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Callable
from typing import Any, Literal

from pydantic import BaseModel, Field

from csp.lm.cache import question_turn, stable_prefix_end

Protocol = Literal["anthropic", "openai"]

# The shortest prefix either provider caches, in tokens (Claude Sonnet and Opus, OpenAI's GPT-4o family).
MIN_CACHEABLE_TOKENS = 1024

# A role as its signature's first output field names it on the wire.
ROLE_BY_OUTPUT = {"program": "task", "reasoning": "task", "check_program": "check", "decision": "steer", "answer": "task"}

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


def _segments(body: dict[str, Any], protocol: Protocol, whole: bool = False) -> list[tuple[Any, bool]]:
    """The request's content in wire order, each piece with whether a prefix may end after it (`whole`: also
    after the last piece, for OpenAI)."""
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
    asked = question_turn([{**m, "content": _text(m.get("content"))} for m in messages])
    for i, message in enumerate(messages):
        role, text = message.get("role"), _text(message.get("content"))
        end = stable_prefix_end(text) if i == asked else 0
        pieces = [text[:end], text[end:]] if 0 < end < len(text) else [text]
        for j, piece in enumerate(pieces):
            last = i == len(messages) - 1 and j == len(pieces) - 1
            out.append(((role, piece), whole or not last or (i == asked and j == 0)))
    return out


def _unmarked(piece: Any) -> Any:
    """A piece of a request as the cache knows it: its content, without a breakpoint marker."""
    if isinstance(piece, tuple):
        return (piece[0], _unmarked(piece[1]))
    if isinstance(piece, dict):
        return {k: v for k, v in piece.items() if k != "cache_control"}
    return piece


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


def wire_call(body: dict[str, Any], protocol: Protocol, count: TokenCounter, whole: bool = False) -> WireCall:
    """One captured request's role, question, input tokens and cacheable prefixes (round still unset)."""
    segments = _segments(body, protocol, whole)
    prefixes: list[Prefix] = []
    text = ""
    for i, (piece, ends) in enumerate(segments):
        text += _piece_text(piece)
        if ends:
            prefixes.append(Prefix(wire=json.dumps([_unmarked(p) for p, _ in segments[: i + 1]], sort_keys=True),
                                   tokens=count(text)))
    messages = body.get("messages", [])
    asked = question_turn([{**m, "content": _text(m.get("content"))} for m in messages])
    turn = _text(messages[asked].get("content")) if asked is not None else ""
    return WireCall(role=_role(body, protocol), question=turn[: stable_prefix_end(turn)], round=0,
                    input_tokens=count(text), prefixes=prefixes)


def replay(bodies: list[dict[str, Any]], protocol: Protocol, count: TokenCounter,
           min_tokens: int = MIN_CACHEABLE_TOKENS) -> list[WireCall]:
    """The requests in the order sent, each with its round and the tokens a cache of every earlier prefix serves."""
    seen: set[str] = set()
    rounds: Counter[tuple[str, str]] = Counter()
    calls = []
    for i, body in enumerate(bodies):
        call = wire_call(body, protocol, count, whole=protocol == "openai" and _extended(bodies, i))
        rounds[(call.role, call.question)] += 1
        call.round = rounds[(call.role, call.question)]
        eligible = [p for p in call.prefixes if p.tokens >= min_tokens]
        call.cached_tokens = max((p.tokens for p in eligible if p.wire in seen), default=0)
        call.written_tokens = max(max((p.tokens for p in eligible if p.wire not in seen), default=0) - call.cached_tokens, 0)
        seen.update(p.wire for p in eligible)
        calls.append(call)
    return calls


def _extends(later: list[Any], earlier: list[Any]) -> bool:
    return len(later) > len(earlier) and later[: len(earlier)] == earlier


def _extended(bodies: list[dict[str, Any]], i: int) -> bool:
    """Whether a request after the i-th starts with its messages and adds more (the next round of a conversation)."""
    mine = bodies[i].get("messages", [])
    return any(_extends(later.get("messages", []), mine) for later in bodies[i + 1:])


def body_of(messages: list[dict[str, Any]], protocol: Protocol, *, extends: bool = False) -> dict[str, Any]:
    """A request body as the protocol sends chat messages: Anthropic takes the system prompt apart, with its
    breakpoints (csp.lm.cache; `extends`: a conversation the next round extends); OpenAI sends the messages
    as they are."""
    if protocol == "openai":
        return {"messages": messages}
    from csp.lm.cache import with_breakpoints

    marked = with_breakpoints(messages, extends=extends)
    system = [block for m in marked if m.get("role") == "system" for block in
              (m["content"] if isinstance(m["content"], list) else [{"type": "text", "text": m["content"]}])]
    return {"system": system, "messages": [m for m in marked if m.get("role") != "system"]}


def bodies_of(requests: list[list[dict[str, Any]]], protocol: Protocol) -> list[dict[str, Any]]:
    """Request bodies of a role's calls in the order made, each marked as a conversation when a later call
    extends it (its messages start with this call's messages and add more)."""
    return [body_of(messages, protocol, extends=any(_extends(later, messages) for later in requests[i + 1:]))
            for i, messages in enumerate(requests)]


def cache_share(calls: list[WireCall]) -> CacheShare:
    """The cacheable share over replayed calls."""
    later = [c for c in calls if c.round >= 2]
    return CacheShare(calls=len(calls), input_tokens=sum(c.input_tokens for c in calls),
                      cached_tokens=sum(c.cached_tokens for c in calls),
                      later_input_tokens=sum(c.input_tokens for c in later),
                      later_cached_tokens=sum(c.cached_tokens for c in later))
