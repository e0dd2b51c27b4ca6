"""Helpers for the wire tests: each shipped model config with the loopback server of its protocol."""

from __future__ import annotations

from dataclasses import dataclass

from csp.testing.fake_anthropic import FakeAnthropicServer
from csp.testing.fake_openai import FakeMistralServer, FakeOpenAIServer
from csp.testing.settings import settings_for

__all__ = ["WIRES", "Wire", "settings_for", "wire_overrides"]


@dataclass(frozen=True)
class Wire:
    """A shipped config, the server speaking its protocol, and the prices a call must be charged.

    Prices are dollars per token, written here from the providers' price lists (not read from
    LiteLLM), so a test fails when the config or LiteLLM's map prices a call otherwise.
    """

    config: str
    server: type[FakeOpenAIServer]
    key_env: str
    key_header: str
    price_in: float
    price_out: float
    price_cache_read: float = 0.0
    price_cache_write: float = 0.0
    cache_read: int = 0   # prompt-cache tokens the server reports per reply
    cache_write: int = 0
    served_model: str | None = None

    @property
    def anthropic(self) -> bool:
        return self.server is FakeAnthropicServer

    def call_cost(self, prompt: int, completion: int) -> float:
        """One reply's price. Anthropic reports cache tokens beside input tokens; OpenAI inside them."""
        fresh = prompt if self.anthropic else prompt - self.cache_read
        return (fresh * self.price_in + completion * self.price_out + self.cache_read * self.price_cache_read
                + self.cache_write * self.price_cache_write)

    def reported_prompt_tokens(self, prompt: int) -> int:
        """Prompt tokens as LiteLLM reports them: Anthropic's cache tokens are added to its input."""
        return prompt + self.cache_read + self.cache_write if self.anthropic else prompt


WIRES = {
    "claude": Wire("claude", FakeAnthropicServer, "ANTHROPIC_API_KEY", "x-api-key", 2e-6, 1e-5, 1e-7, 2.5e-6,
                   cache_read=1000, cache_write=200),
    "claude35": Wire("claude35", FakeAnthropicServer, "ANTHROPIC_API_KEY", "x-api-key", 3e-6, 1.5e-5, 3e-7, 3.75e-6,
                     cache_read=1000, cache_write=200),
    "gpt4o": Wire("gpt4o", FakeOpenAIServer, "OPENAI_API_KEY", "authorization", 2.5e-6, 1e-5, 1.25e-6,
                  cache_read=40),
    "local": Wire("local", FakeOpenAIServer, "CSP_TEST_LOCAL_KEY", "authorization", 0.0, 0.0,
                  served_model="Qwen2.5-7B-Instruct"),
    "mistral_large": Wire("mistral_large", FakeMistralServer, "MISTRAL_API_KEY", "authorization", 7e-7, 2.1e-6),
}


def wire_overrides(wire: Wire, base_url: str, *extra: str) -> list[str]:
    """One gridworld instance with the shipped config pointed at the loopback server."""
    key = [f"model.api_key_env={wire.key_env}"] if wire.config == "local" else []
    return ["+task=gridworld", f"model={wire.config}", f"model.api_base={base_url}", "ids=[t1_00]",
            "runner.progress=false", "model.cache=false", *key, *extra]
