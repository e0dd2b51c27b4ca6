"""Language models from config: hosted providers and local OpenAI-compatible servers through
LiteLLM, and the offline `oracle`; one model per role when the config asks for it.

Provider calls go through DSPy's LiteLLM engine (`engine="litellm"`), chosen deliberately over
DSPy 3.4's native client: LiteLLM reaches every provider and any OpenAI-compatible server by
`api_base`, and its local cost map prices each call without network access, which the budget
cap and the reports rely on. Retries (with DSPy's backoff, honouring `Retry-After`) are DSPy's.
Prices a model config sets are registered with LiteLLM, so its cost calculation uses them.
"""

from __future__ import annotations

import os
from types import ModuleType
from typing import Any, Literal

import dspy
from pydantic import BaseModel, ConfigDict, Field

from csp.faults import CallOrigin, TruncatedReply, attach_origin, note_call
from csp.lm_usage import CallSettings, Usage
from csp.oracle.engine import ORACLE_NAME, OracleEngine
from csp.prompt_cache import marks_breakpoints, with_breakpoints
from csp.tasks.base import Instance, Task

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
    provider: Literal["litellm", "oracle"] = "litellm"
    name: str = Field(description="LiteLLM model string, e.g. anthropic/claude-sonnet-5-5")
    api_key_env: str | None = Field(default=None, description="environment variable holding the key")
    api_base: str | None = None
    temperature: float = 0.0
    max_tokens: int = 4096
    num_retries: int = 4
    timeout_s: float = 600.0
    cache: bool = True
    # Provider prompt caching (csp.prompt_cache): breakpoints after each role's stable prefix where the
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

    @property
    def is_oracle(self) -> bool:
        return self.provider == "oracle"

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


# What `warm_litellm` passes on of an LM's settings: enough for LiteLLM to pick the provider's path.
_WARM_KWARGS = ("temperature", "max_tokens", "api_base", "api_key")


def warm_litellm(lm: dspy.LM) -> None:
    """Load now, in this thread, what LiteLLM loads lazily at its first completion for `lm`'s provider.

    Beyond its import, LiteLLM's first completion imports some ninety modules (provider configs, its
    proxy's types, cost-map helpers), builds pydantic models and, for Anthropic, loads a tokenizer.
    Worker threads starting together all queue on those import locks: on 2 cores the first wave of a
    run at concurrency 8 or 16 spent 1.0-1.4 s per instance (quiet; up to 2.9 s at load 6) before its
    first request left, against 0.01-0.03 s for later instances. One offline completion
    (`mock_response`: no request is sent, nothing is charged) loads it all once, here.
    """
    litellm = offline_litellm()
    kwargs = {key: lm.kwargs[key] for key in _WARM_KWARGS if key in lm.kwargs}
    try:
        litellm.completion(model=lm.model, messages=[{"role": "user", "content": "warm-up"}],
                           mock_response="ok", num_retries=0, **kwargs)
        getattr(litellm, "encoding", None)  # the tokenizer its Anthropic path counts tokens with
    except Exception:  # only a warm-up: a real problem is reported by the first real call
        pass


def check_credentials(configs: list[ModelConfig]) -> None:
    """Fail before the first instance when any configured model lacks its key."""
    for config in configs:
        if not config.is_oracle:
            config.api_key()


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
    if config.is_oracle or not facts:
        return
    litellm = offline_litellm()
    model, provider = wire_name(config.name)
    # Anthropic, OpenAI and Mistral entries are keyed by the bare model name with their provider.
    litellm.register_model({model: {**facts, "litellm_provider": provider, "mode": "chat"}})


# Where AccountedLM keeps a reply's token counts among LiteLLM's hidden params.
USAGE_KEY = "csp_usage"


def finish_reason(entry: dict[str, Any]) -> str | None:
    """Why the provider stopped writing one reply (stop, length, tool_calls, content_filter), from its history entry."""
    response = entry.get("response")
    choices = response.get("choices") if isinstance(response, dict) else getattr(response, "choices", None)
    if not choices:
        return None
    first = choices[0]
    reason = first.get("finish_reason") if isinstance(first, dict) else getattr(first, "finish_reason", None)
    return str(reason) if reason else None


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
    if config.is_oracle:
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


def call_origin(config: ModelConfig, role: str | None) -> CallOrigin:
    """Who makes a role's calls, and where they go, as faults name it."""
    sent, provider = wire_name(config.name)
    return CallOrigin(role=role, model_id=config.id, api_base=config.api_base, key_env=config.api_key_env,
                      sent_model=sent, provider=provider, num_retries=config.num_retries, timeout_s=config.timeout_s)


class AccountedLM(dspy.LM):
    """dspy.LM that keeps each reply's token counts where DSPy's cache keeps them, records why each reply
    stopped, acts on truncated replies, and marks its failures with the role and address they came from.

    DSPy clears `usage` on a reply it serves from its cache; the counts stashed in the reply's
    LiteLLM hidden params survive, so cache-served calls can be counted apart, tokens included.
    """

    def __init__(self, model: str, *, config: ModelConfig | None = None, **kwargs: Any):
        super().__init__(model, **kwargs)
        # DSPy's load_state rebuilds an LM from its model string alone; such a copy records and never retries.
        self.config = config or ModelConfig(id=model, name=model)
        self.role: str | None = None  # set on each instance's copy by the evaluator

    def _check_truncation(self, results: Any) -> None:
        # Called once per reply that came from the provider, before DSPy stores it in its cache.
        # DSPy's own check only logs a warning tied to no instance; truncation is acted on in __call__.
        usage = getattr(results, "usage", None)
        hidden = getattr(results, "_hidden_params", None)
        if usage and isinstance(hidden, dict):
            hidden[USAGE_KEY] = {"prompt_tokens": int(getattr(usage, "prompt_tokens", 0) or 0),
                                 "completion_tokens": int(getattr(usage, "completion_tokens", 0) or 0)}

    def update_history(self, entry: dict[str, Any]) -> None:
        entry["finish_reason"] = finish_reason(entry)
        super().update_history(entry)

    def __call__(self, prompt: Any = None, *, messages: Any = None, **kwargs: Any) -> Any:
        origin = self._origin()
        note_call(origin)
        if messages and self.config.prompt_cache and marks_breakpoints(origin.provider):
            messages = with_breakpoints(messages)
        try:
            before = len(self.history)
            outputs = super().__call__(prompt, messages=messages, **kwargs)
            if not self._truncated(before):
                return outputs
            limit = int(kwargs.get("max_tokens") or self.kwargs.get("max_tokens") or 0) or None
            ceiling = model_max_output_tokens(self.config)
            if self.config.on_truncation == "retry" and limit and (ceiling is None or limit < ceiling):
                doubled = min(2 * limit, ceiling) if ceiling else 2 * limit
                before = len(self.history)
                outputs = super().__call__(prompt, messages=messages, **{**kwargs, "max_tokens": doubled})
                if not self._truncated(before):
                    return outputs
                raise TruncatedReply(doubled, retried=True)
            raise TruncatedReply(limit)
        except Exception as exc:
            attach_origin(exc, origin)
            raise

    def _origin(self) -> CallOrigin:
        """Who makes this LM's calls, worked out once per role (it names the provider through LiteLLM)."""
        cached: CallOrigin | None = getattr(self, "_origin_cache", None)
        if cached is None or cached.role != self.role:
            cached = self._origin_cache = call_origin(self.config, self.role)
        return cached

    def _truncated(self, since: int) -> bool:
        """Whether a reply recorded since history entry `since` was cut at the output limit."""
        return any(entry.get("finish_reason") == "length" for entry in self.history[since:])


def build_lm(config: ModelConfig, *, task: Task | None = None, instances: list[Instance] | None = None,
             variant: str = "plain") -> dspy.LM:
    """A dspy.LM for one model config (the oracle needs the task and its instances)."""
    if config.is_oracle:
        if task is None:
            raise ValueError("the oracle model needs the task it answers for")
        engine = OracleEngine(task, instances or [], variant=variant)
        return dspy.LM(f"{ORACLE_NAME}/{task.name}", engine=engine, cache=False, num_retries=0)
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
    return AccountedLM(config.name, config=config, engine="litellm", temperature=config.temperature, max_tokens=config.max_tokens,
                   num_retries=config.num_retries, cache=config.cache, timeout=config.timeout_s, **kwargs)


def describe(config: ModelConfig) -> str:
    """The model as outputs name it: the oracle always says it is the oracle."""
    if config.is_oracle:
        return "oracle (reference solver, not an LLM)"
    return config.name


def call_settings(config: ModelConfig, lm: dspy.LM | None = None) -> CallSettings:
    """The settings a role's calls are made with, and the model versions its server reported."""
    served: list[str] = []
    for entry in getattr(lm, "history", []) if lm is not None else []:
        version = entry.get("response_model")
        if version and version not in served:
            served.append(str(version))
    if config.is_oracle:
        return CallSettings(model=ORACLE_NAME, sent_model=ORACLE_NAME, provider="oracle", served_models=served)
    sent, provider = wire_name(config.name)
    kwargs = lm.kwargs if lm is not None else {}
    return CallSettings(model=config.name, sent_model=sent, provider=provider, served_models=served,
                        temperature=kwargs.get("temperature", config.temperature),
                        max_tokens=kwargs.get("max_tokens", config.max_tokens),
                        logprobs=bool(kwargs.get("logprobs", config.logprobs)), on_truncation=config.on_truncation,
                        prompt_cache=config.prompt_cache if marks_breakpoints(provider) else None)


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
