"""What a result records about its LM calls: each role's effective call settings and the usage split
into calls the provider served (real spend) and calls DSPy's cache answered (free), counted from LM history."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

# Where AccountedLM keeps a reply's token counts among LiteLLM's hidden params.
USAGE_KEY = "csp_usage"


class CallSettings(BaseModel):
    """The settings one role's calls were actually made with."""

    model: str = Field(description="the model config's LiteLLM string, e.g. anthropic/claude-sonnet-5-5")
    sent_model: str = Field(description="the model name as sent to the provider, e.g. claude-sonnet-5-5")
    provider: str | None = Field(default=None, description="LiteLLM's provider for the model; oracle for the oracle")
    served_models: list[str] = Field(default_factory=list, description="the model versions the server reported")
    temperature: float | None = None
    max_tokens: int | None = Field(default=None, description="the output-token limit sent with each call")
    logprobs: bool = False
    on_truncation: str | None = Field(default=None, description="record | retry: what a reply cut at max_tokens "
                                      "led to (None for the oracle and in results written before it was recorded)")
    prompt_cache: bool | None = Field(default=None, description="whether requests marked the provider's prompt-cache "
                                      "breakpoints (None for the oracle and for providers that cache by themselves)")


class Usage(BaseModel):
    """Calls, tokens and dollars, with cache-served calls counted apart from what was spent."""

    calls: int = 0
    tokens_in: int = 0
    tokens_out: int = 0
    cost_usd: float = Field(default=0.0, description="real spend: calls the provider served")
    cached_calls: int = 0
    cached_tokens_in: int = 0
    cached_tokens_out: int = 0
    cached_cost_usd: float = Field(default=0.0, description="what the cache-served calls cost when first made")


def is_cached(entry: dict[str, Any]) -> bool:
    """Whether DSPy's cache answered this history entry (no request reached the provider)."""
    return bool(getattr(entry.get("response"), "cache_hit", False) or entry.get("cache_hit"))


def entry_tokens(entry: dict[str, Any]) -> tuple[int, int]:
    """Prompt and completion tokens of one call; for a cache-served call, those of the original reply."""
    usage = entry.get("usage") or {}
    if is_cached(entry):
        hidden = getattr(entry.get("response"), "_hidden_params", None) or {}
        usage = hidden.get(USAGE_KEY) or {}
    return int(usage.get("prompt_tokens") or 0), int(usage.get("completion_tokens") or 0)


def usage_of(history: list[dict[str, Any]]) -> Usage:
    """Calls, tokens and dollars over LM history entries; cache-served calls apart and free."""
    usage = Usage()
    for entry in history:
        tokens_in, tokens_out = entry_tokens(entry)
        cost = float(entry.get("cost") or 0.0)
        if is_cached(entry):
            usage.cached_calls += 1
            usage.cached_tokens_in += tokens_in
            usage.cached_tokens_out += tokens_out
            usage.cached_cost_usd += cost
        else:
            usage.calls += 1
            usage.tokens_in += tokens_in
            usage.tokens_out += tokens_out
            usage.cost_usd += cost
    return usage


def real_cost(entry: dict[str, Any]) -> float:
    """What one call cost: nothing when DSPy's cache answered it."""
    return 0.0 if is_cached(entry) else float(entry.get("cost") or 0.0)
