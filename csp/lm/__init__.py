"""Language models from config: each model config's provider (registered by decorator; `litellm` and the offline
`oracle` ship), the LMs they build, their preflight and what a result records of their calls.

A third provider is one module: a `Provider` subclass under `@register_provider("name")`, imported before
the model config that names it is read.
"""

from csp.lm import providers  # noqa: F401  (registers the shipped providers)
from csp.lm.accounted import AccountedLM, call_origin, finish_reason, warm_litellm
from csp.lm.build import build_lm, call_settings, check_credentials, describe
from csp.lm.config import PRICE_FIELDS, ROLES, MissingAPIKey, ModelConfig, Role
from csp.lm.model_map import (
    keep_litellm_offline,
    model_facts,
    model_max_output_tokens,
    offline_litellm,
    register_prices,
    token_price,
    wire_name,
)
from csp.lm.registry import Provider, get_provider, provider_names, provider_of, register_provider
from csp.lm.usage import USAGE_KEY, CallSettings, Usage, entry_tokens, is_cached, real_cost, usage_of

__all__ = [
    "PRICE_FIELDS", "ROLES", "USAGE_KEY", "AccountedLM", "CallSettings", "MissingAPIKey", "ModelConfig", "Provider",
    "Role", "Usage", "build_lm", "call_origin", "call_settings", "check_credentials", "describe", "entry_tokens",
    "finish_reason", "get_provider", "is_cached", "keep_litellm_offline", "model_facts", "model_max_output_tokens",
    "offline_litellm", "provider_names", "provider_of", "real_cost", "register_prices", "register_provider",
    "token_price", "usage_of", "warm_litellm", "wire_name",
]
