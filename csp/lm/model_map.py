"""LiteLLM loaded offline, and what its model map says of a model: the name it sends, prices and output limit.

Prices a model config sets are registered with LiteLLM, so its cost calculation uses them.
"""

from __future__ import annotations

import os
from types import ModuleType
from typing import Any

from csp.lm.config import ModelConfig
from csp.lm.registry import provider_of


def keep_litellm_offline() -> None:
    """Tell LiteLLM, before it is first imported, never to fetch a catalogue from the network.

    LiteLLM reads these settings at import, so they are set where a command line, a run or an LM
    starts (csp.cli, the evaluator, `build_lm`, `offline_litellm`), before anything loads it. A user's
    own setting wins.
    """
    # Price calls from the cost map shipped with LiteLLM; never fetch it from the network.
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    # Nor any other catalogue LiteLLM would fetch on its own (Anthropic's beta headers, tokenizers).
    os.environ.setdefault("LITELLM_OFFLINE_MODE", "true")


def offline_litellm() -> ModuleType:
    """LiteLLM, loaded offline (keep_litellm_offline) and quiet; every use of it in csp goes through here."""
    keep_litellm_offline()
    import litellm

    litellm.suppress_debug_info = True  # its exceptions otherwise print help banners to stdout
    return litellm


def wire_name(name: str) -> tuple[str, str | None]:
    """The model name LiteLLM sends to the provider, and the provider (None when LiteLLM knows none)."""
    litellm = offline_litellm()
    try:
        model, provider, _, _ = litellm.get_llm_provider(name)
    except Exception:  # LiteLLM's BadRequestError for a name without a known provider
        return name, None
    return model, provider


def register_prices(config: ModelConfig) -> None:
    """Make LiteLLM's cost calculation (and the preflight) use the prices and output limit the config
    sets, merged over the model's map entry."""
    facts: dict[str, Any] = config.prices()
    if config.max_output_tokens is not None:
        facts["max_output_tokens"] = config.max_output_tokens
    if not provider_of(config).costs_money or not facts:
        return
    litellm = offline_litellm()
    model, provider = wire_name(config.name)
    # Anthropic, OpenAI and Mistral entries are keyed by the bare model name with their provider.
    litellm.register_model({model: {**facts, "litellm_provider": provider, "mode": "chat"}})


def model_facts(config: ModelConfig) -> dict[str, Any]:
    """The model's entry in LiteLLM's model map (with the prices and limits the config registered); {} when unlisted.

    Read from the map itself: `litellm.get_model_info` also answers for unlisted names of a known family,
    with made-up limits and zero prices."""
    litellm = offline_litellm()
    sent, _provider = wire_name(config.name)
    entry = litellm.model_cost.get(config.name) or litellm.model_cost.get(sent)
    return dict(entry) if isinstance(entry, dict) else {}


def token_price(config: ModelConfig, tokens_in: int, tokens_out: int) -> float | None:
    """Dollars for the tokens at the model's prices (the config's own, else LiteLLM's map); None when unpriced."""
    if not provider_of(config).costs_money:
        return 0.0
    if config.input_cost_per_token is not None and config.output_cost_per_token is not None:
        return tokens_in * config.input_cost_per_token + tokens_out * config.output_cost_per_token
    litellm = offline_litellm()
    try:
        cost_in, cost_out = litellm.cost_per_token(model=config.name, prompt_tokens=tokens_in,
                                                   completion_tokens=tokens_out)
    except Exception:  # LiteLLM raises for a model its map does not price
        return None
    return float(cost_in) + float(cost_out)


def model_max_output_tokens(config: ModelConfig) -> int | None:
    """The model's output-token maximum: the config's own, else LiteLLM's model map (None when unknown)."""
    if config.max_output_tokens is not None:
        return config.max_output_tokens
    facts = model_facts(config)
    value = facts.get("max_output_tokens") or facts.get("max_tokens")
    return int(value) if value else None
