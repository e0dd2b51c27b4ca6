"""The `litellm` provider: hosted models and local OpenAI-compatible servers, called through LiteLLM."""

from __future__ import annotations

from typing import TYPE_CHECKING

import dspy

from csp.lm.accounted import AccountedLM, warm_litellm
from csp.lm.cache import marks_breakpoints
from csp.lm.check import litellm_preflight
from csp.lm.config import ModelConfig
from csp.lm.model_map import offline_litellm, register_prices, wire_name
from csp.lm.registry import Provider, register_provider
from csp.lm.usage import CallSettings

if TYPE_CHECKING:
    from csp.tasks.base import Instance, Task


@register_provider("litellm")
class LiteLLMProvider(Provider):
    """Any model LiteLLM reaches: priced from the config or LiteLLM's model map, keyed by an environment variable."""

    costs_money = True

    def build(self, config: ModelConfig, *, task: Task | None, instances: list[Instance], variant: str) -> dspy.LM:
        offline_litellm()  # before DSPy's client loads LiteLLM at the first call
        kwargs: dict[str, object] = {}
        key = config.api_key()
        if key is not None:
            kwargs["api_key"] = key
        elif config.api_base:
            # OpenAI-compatible local servers mostly ignore the key, but the client insists on one.
            kwargs["api_key"] = "no-key-needed"
        if config.api_base:
            kwargs["api_base"] = config.api_base
        if config.logprobs:
            kwargs["logprobs"] = True
        register_prices(config)
        return AccountedLM(config.name, config=config, engine="litellm", temperature=config.temperature,
                           max_tokens=config.max_tokens, num_retries=config.num_retries, cache=config.cache,
                           timeout=config.timeout_s, **kwargs)

    def call_settings(self, config: ModelConfig, lm: dspy.LM | None, served: list[str]) -> CallSettings:
        sent, provider = wire_name(config.name)
        kwargs = lm.kwargs if lm is not None else {}
        return CallSettings(model=config.name, sent_model=sent, provider=provider, served_models=served,
                            temperature=kwargs.get("temperature", config.temperature),
                            max_tokens=kwargs.get("max_tokens", config.max_tokens),
                            logprobs=bool(kwargs.get("logprobs", config.logprobs)), on_truncation=config.on_truncation,
                            prompt_cache=config.prompt_cache if marks_breakpoints(provider) else None)

    def check_credentials(self, config: ModelConfig) -> None:
        config.api_key()

    def preflight(self, config: ModelConfig, *, key: str, extra_params: dict[str, object] | None,
                  asked_by: str) -> list[str]:
        return litellm_preflight(config, key=key, extra_params=extra_params, asked_by=asked_by)

    def warm(self, lm: dspy.LM) -> str | None:
        warm_litellm(lm)
        return f"LiteLLM for {lm.model}"
