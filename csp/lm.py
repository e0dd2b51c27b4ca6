"""Language models from config: hosted providers and local OpenAI-compatible servers through
LiteLLM, and the offline `oracle`; one model per role when the config asks for it.

Provider calls go through DSPy's LiteLLM engine (`engine="litellm"`), chosen deliberately over
DSPy 3.4's native client: LiteLLM reaches every provider and any OpenAI-compatible server by
`api_base`, and its local cost map prices each call without network access, which the budget
cap and the reports rely on. Retries (with DSPy's backoff, honouring `Retry-After`) are DSPy's.
"""

from __future__ import annotations

import os
from typing import Literal

import dspy
from pydantic import BaseModel, ConfigDict, Field

from csp.oracle import ORACLE_NAME, OracleEngine
from csp.tasks.base import Instance, Task

# Price calls from the cost map shipped with LiteLLM; never fetch it from the network.
os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")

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
    logprobs: bool = False
    # Per-role overrides: the id of another model config (resolved before building).
    task: str | None = None
    check: str | None = None
    steer: str | None = None

    @property
    def is_oracle(self) -> bool:
        return self.provider == "oracle"

    def api_key(self) -> str | None:
        if not self.api_key_env:
            return None
        value = os.environ.get(self.api_key_env)
        if not value:
            raise MissingAPIKey(f"model {self.id!r} needs an API key: set the environment variable {self.api_key_env}")
        return value


def check_credentials(configs: list[ModelConfig]) -> None:
    """Fail before the first instance when any configured model lacks its key."""
    for config in configs:
        if not config.is_oracle:
            config.api_key()


def build_lm(config: ModelConfig, *, task: Task | None = None, instances: list[Instance] | None = None,
             variant: str = "plain") -> dspy.LM:
    """A dspy.LM for one model config (the oracle needs the task and its instances)."""
    if config.is_oracle:
        if task is None:
            raise ValueError("the oracle model needs the task it answers for")
        engine = OracleEngine(task, instances or [], variant=variant)
        return dspy.LM(f"{ORACLE_NAME}/{task.name}", engine=engine, cache=False, num_retries=0)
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
    return dspy.LM(config.name, engine="litellm", temperature=config.temperature, max_tokens=config.max_tokens,
                   num_retries=config.num_retries, cache=config.cache, timeout=config.timeout_s, **kwargs)


def describe(config: ModelConfig) -> str:
    """The model as outputs name it: the oracle always says it is the oracle."""
    if config.is_oracle:
        return "oracle (reference solver, not an LLM)"
    return config.name
