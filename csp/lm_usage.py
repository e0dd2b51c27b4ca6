"""What a result records about its LM calls: each role's effective call settings and the usage split
into calls the provider served (real spend) and calls DSPy's cache answered (free)."""

from __future__ import annotations

from pydantic import BaseModel, Field

# Text per token, as a rough rule for English and code where no tokenizer is at hand (none is fetched
# offline): the oracle's token counts, and the cost estimates made before any call, use it.
CHARS_PER_TOKEN = 4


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
