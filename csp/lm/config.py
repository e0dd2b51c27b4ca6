"""One model as a config names it: its provider, LiteLLM name, key variable, limits, prices and per-role models."""

from __future__ import annotations

import os
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from csp.lm.registry import get_provider

# The per-token prices a model config may set, named as LiteLLM's model map names them.
PRICE_FIELDS = ("input_cost_per_token", "output_cost_per_token", "cache_read_input_token_cost",
                "cache_creation_input_token_cost")

Role = Literal["task", "check", "steer"]
ROLES: tuple[Role, ...] = ("task", "check", "steer")


class MissingAPIKey(RuntimeError):
    """The environment variable holding a provider key is unset."""


class ModelConfig(BaseModel):
    """One model as `conf/model/<name>.yaml` describes it. Keys are named by variable, never stored."""

    model_config = ConfigDict(extra="forbid")

    id: str = Field(description="the config name, e.g. claude, gpt4o, local, oracle")
    provider: str = Field(default="litellm", description="who answers its calls: a registered provider "
                          "(csp.lm.providers), litellm or oracle as shipped")
    name: str = Field(description="LiteLLM model string, e.g. anthropic/claude-sonnet-5-5")
    api_key_env: str | None = Field(default=None, description="environment variable holding the key")
    api_base: str | None = None
    temperature: float = 0.0
    max_tokens: int = 4096
    num_retries: int = 4
    timeout_s: float = 600.0
    cache: bool = True
    # Provider prompt caching (csp.lm.cache): breakpoints after each role's stable prefix where the
    # protocol asks for them (Anthropic); OpenAI caches long prefixes by itself.
    prompt_cache: bool = True
    logprobs: bool = False
    # Prices in dollars per token; unset ones come from LiteLLM's model map.
    input_cost_per_token: float | None = Field(default=None, ge=0)
    output_cost_per_token: float | None = Field(default=None, ge=0)
    cache_read_input_token_cost: float | None = Field(default=None, ge=0, description="prompt-cache reads")
    cache_creation_input_token_cost: float | None = Field(default=None, ge=0, description="prompt-cache writes")
    max_output_tokens: int | None = Field(default=None, ge=1, description="the model's output-token maximum, "
                                          "for a model LiteLLM's map does not list")
    # A reply cut at max_tokens: `record` fails the instance as `truncated` (the run measures the model at
    # the configured limit); `retry` asks once more with the limit doubled, up to the model's maximum.
    on_truncation: Literal["record", "retry"] = "record"
    # Per-role overrides: the id of another model config (resolved before building).
    task: str | None = None
    check: str | None = None
    steer: str | None = None

    @field_validator("provider")
    @classmethod
    def _registered(cls, name: str) -> str:
        get_provider(name)  # raises for a name no provider registered
        return name

    def prices(self) -> dict[str, float]:
        """The prices this config sets itself."""
        return {key: getattr(self, key) for key in PRICE_FIELDS if getattr(self, key) is not None}

    def api_key(self) -> str | None:
        if not self.api_key_env:
            return None
        value = os.environ.get(self.api_key_env)
        if not value:
            raise MissingAPIKey(f"model {self.id!r} needs an API key: set the environment variable {self.api_key_env}")
        return value
