"""A model config's dspy.LM and what the harness asks of it, each answered by the config's provider."""

from __future__ import annotations

from typing import Any

import dspy

from csp.lm.config import ModelConfig
from csp.lm.registry import provider_of
from csp.lm.usage import CallSettings
from csp.tasks.base import Instance, Task


def build_lm(config: ModelConfig, *, task: Task | None = None, instances: list[Instance] | None = None,
             variant: str = "plain") -> dspy.LM:
    """A dspy.LM for one model config (the oracle needs the task and its instances)."""
    return provider_of(config).build(config, task=task, instances=instances or [], variant=variant)


def check_credentials(configs: list[ModelConfig]) -> None:
    """Fail before the first instance when any configured model lacks its key."""
    for config in configs:
        provider_of(config).check_credentials(config)


def describe(config: ModelConfig) -> str:
    """The model as outputs name it: the oracle always says it is the oracle."""
    return provider_of(config).describe(config)


def call_settings(config: ModelConfig, lm: dspy.LM | None = None) -> CallSettings:
    """The settings a role's calls are made with, and the model versions its server reported."""
    served: list[str] = []
    history: list[dict[str, Any]] = getattr(lm, "history", []) if lm is not None else []
    for entry in history:
        version = entry.get("response_model")
        if version and version not in served:
            served.append(str(version))
    return provider_of(config).call_settings(config, lm, served)
