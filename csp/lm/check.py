"""Preflight of every role's model against LiteLLM's model metadata, before the first instance.

A parameter the model does not accept, an output-token limit above its maximum, log-probabilities
it cannot return, or a name LiteLLM does not know stops the run in one line; nothing is dropped
silently. A model without a price is announced once, and a budget cap refuses it.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel

from csp.lm.config import ModelConfig
from csp.lm.model_map import offline_litellm, register_prices, wire_name
from csp.lm.registry import provider_of

# The log-probabilities SayCan's likelihood scoring asks for (csp/methods/saycan.py).
SAYCAN_LOGPROBS = {"logprobs": True, "top_logprobs": 20}


class ModelRejected(ValueError):
    """A model setting the model does not accept; one line, exit 2."""


class ModelFacts(BaseModel):
    """What LiteLLM's model metadata says about one model."""

    sent_model: str
    provider: str | None
    known: bool
    max_output_tokens: int | None = None
    sampling: bool = True  # False: the model takes no sampling parameters but temperature=1
    params: list[str] = []
    priced: bool = False


def facts(name: str) -> ModelFacts:
    """LiteLLM's metadata for a model string (after any prices a config registered).

    Known means listed in LiteLLM's model map; `litellm.get_model_info` also answers for unlisted
    names of a known family, with made-up limits and zero prices, which must not pass for facts.
    """
    litellm = offline_litellm()
    sent, provider = wire_name(name)
    if provider is None:
        return ModelFacts(sent_model=sent, provider=None, known=False)
    params = list(litellm.get_supported_openai_params(model=sent, custom_llm_provider=provider) or [])
    entry: dict[str, Any] | None = litellm.model_cost.get(name) or litellm.model_cost.get(sent)
    if entry is None:
        return ModelFacts(sent_model=sent, provider=provider, known=False, params=params)
    return ModelFacts(sent_model=sent, provider=provider, known=True, params=params,
                      max_output_tokens=entry.get("max_output_tokens") or entry.get("max_tokens"),
                      sampling=entry.get("supports_sampling_params") is not False,
                      priced=entry.get("input_cost_per_token") is not None
                      and entry.get("output_cost_per_token") is not None)


def check_model(config: ModelConfig, *, key: str = "model.", extra_params: dict[str, Any] | None = None,
                asked_by: str = "") -> list[str]:
    """Warnings for one model config, from its provider's preflight; raises ModelRejected for a setting the
    model does not accept.

    `key` prefixes a setting as the user names it (`model.` for the run's model, `model.steer=gpt4o: `
    for a role's own config); `extra_params` are parameters a method adds to its calls (`asked_by`
    names that method setting).
    """
    return provider_of(config).preflight(config, key=key, extra_params=extra_params, asked_by=asked_by)


def litellm_preflight(config: ModelConfig, *, key: str, extra_params: dict[str, Any] | None,
                      asked_by: str) -> list[str]:
    """The preflight of a model LiteLLM calls: its settings against LiteLLM's model metadata."""
    register_prices(config)
    f = facts(config.name)
    if f.provider is None:
        raise ModelRejected(f"{key}name={config.name}: LiteLLM knows no provider for it; name it as "
                            "provider/model, e.g. anthropic/claude-sonnet-5-5 or openai/NAME for an "
                            "OpenAI-compatible server")
    if not f.known and not config.api_base and not config.prices():
        raise ModelRejected(f"{key}name={config.name}: unknown model name; LiteLLM's model metadata has no "
                            f"{f.provider} model {f.sent_model!r}. Check the name, or set its prices "
                            f"({_prices_hint(key, config)}) to use it anyway")
    if not f.sampling and config.temperature != 1:
        raise ModelRejected(f"{key}temperature={config.temperature:g} is not accepted by {config.name}: "
                            "LiteLLM's model metadata says it takes only temperature=1")
    if "temperature" not in f.params:
        raise ModelRejected(f"{key}temperature: {config.name} takes no temperature parameter (LiteLLM's "
                            "supported parameters)")
    if f.max_output_tokens is not None and config.max_tokens > f.max_output_tokens:
        raise ModelRejected(f"{key}max_tokens={config.max_tokens} is above {config.name}'s output limit: "
                            f"it accepts at most {f.max_output_tokens}")
    if config.max_tokens < 1:
        raise ModelRejected(f"{key}max_tokens={config.max_tokens}: the output-token limit must be at least 1")
    if config.logprobs and "logprobs" not in f.params:
        raise ModelRejected(f"{key}logprobs=true is not accepted by {config.name}: LiteLLM lists no logprobs "
                            "parameter for it; set it false")
    if extra_params and "logprobs" in extra_params and "logprobs" not in f.params:
        raise ModelRejected(f"{asked_by} needs log-probabilities, which {config.name} does not return (LiteLLM "
                            "lists no logprobs parameter for it); use another scoring or another model")
    _dry_run(config, f.sent_model, f.provider, {**(extra_params or {})}, key)
    if f.known and f.priced:
        return []
    return [f"warning: model {config.id} ({config.name}) has no price in LiteLLM's model map: its calls count "
            f"as $0 in results and budgets; set {_prices_hint(key, config)}"]


def _dry_run(config: ModelConfig, sent_model: str, provider: str, extra: dict[str, Any], key: str) -> None:
    """Map the call's parameters as LiteLLM will, so anything else it would refuse is refused now."""
    offline_litellm()
    from litellm.utils import get_optional_params

    params: dict[str, Any] = {"temperature": config.temperature, "max_tokens": config.max_tokens, **extra}
    if config.logprobs:
        params["logprobs"] = True
    try:
        get_optional_params(model=sent_model, custom_llm_provider=provider, drop_params=False, **params)
    except Exception as exc:
        text = str(getattr(exc, "message", None) or exc).replace("litellm.UnsupportedParamsError: ", "")
        first = text.split(". ")[0].splitlines()[0]
        raise ModelRejected(f"{key}name={config.name} refuses a call parameter (LiteLLM): {first}") from None


def check_models(model: ModelConfig, roles: dict[str, ModelConfig], *, max_cost_usd: float | None,
                 method: dict[str, Any]) -> list[str]:
    """Check the run's model and each role's own model; returns the warnings to print at start."""
    configs: list[tuple[str, ModelConfig, list[str]]] = [("model.", model, ["task", "check", "steer"])]
    for role, config in roles.items():
        configs = [(k, c, [r for r in rs if r != role]) for k, c, rs in configs]
        configs.append((f"model.{role}={config.id}: ", config, [role]))
    saycan_logprobs = method.get("kind", method.get("name")) == "saycan" and method.get("scoring") == "logprobs"
    warnings: list[str] = []
    for key, config, served in configs:
        if not served:
            continue  # every role this config would serve has its own model
        extra = SAYCAN_LOGPROBS if saycan_logprobs and "task" in served else None
        for line in check_model(config, key=key, extra_params=extra, asked_by="method.scoring=logprobs"):
            if line not in warnings:
                warnings.append(line)
        if max_cost_usd is not None and provider_of(config).costs_money and not _priced(config):
            raise ModelRejected(f"runner.max_cost_usd={max_cost_usd:g} cannot be enforced: model {config.id} "
                                f"({config.name}) has no price; set {_prices_hint(key, config)}")
    return warnings


def _prices_hint(key: str, config: ModelConfig) -> str:
    """Where the user sets the prices: on the command line for the run's model, else in the role's config."""
    if key == "model.":
        return "model.input_cost_per_token and model.output_cost_per_token"
    return f"input_cost_per_token and output_cost_per_token in conf/model/{config.id}.yaml"


def _priced(config: ModelConfig) -> bool:
    f = facts(config.name)
    return f.known and f.priced


def check_run_models(settings: Any) -> list[str]:
    """The preflight of a run's settings (csp.run.settings.RunSettings); returns the warnings to print."""
    return check_models(settings.model, settings.roles, max_cost_usd=settings.runner.max_cost_usd,
                        method=settings.method.params())
