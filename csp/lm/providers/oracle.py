"""The `oracle` provider: every role answered offline from the task's reference solver (csp.oracle). Not an LLM."""

from __future__ import annotations

from typing import TYPE_CHECKING

import dspy

from csp.lm.config import ModelConfig
from csp.lm.registry import Provider, register_provider
from csp.lm.usage import CallSettings

if TYPE_CHECKING:
    from csp.tasks.base import Instance, Task


@register_provider("oracle")
class OracleProvider(Provider):
    """The reference solver behind DSPy's LM interface: free, keyless, and labelled an oracle in every result."""

    answers_from_reference = True

    def build(self, config: ModelConfig, *, task: Task | None, instances: list[Instance], variant: str) -> dspy.LM:
        if task is None:
            raise ValueError("the oracle model needs the task it answers for")
        # Loaded only when an oracle is built: the oracle package (its responders and the tasks' solvers) is heavy.
        from csp.oracle.engine import ORACLE_NAME, OracleEngine

        engine = OracleEngine(task, instances, variant=variant)
        return dspy.LM(f"{ORACLE_NAME}/{task.name}", engine=engine, cache=False, num_retries=0)

    def describe(self, config: ModelConfig) -> str:
        return "oracle (reference solver, not an LLM)"

    def call_settings(self, config: ModelConfig, lm: dspy.LM | None, served: list[str]) -> CallSettings:
        from csp.oracle.engine import ORACLE_NAME

        return CallSettings(model=ORACLE_NAME, sent_model=ORACLE_NAME, provider="oracle", served_models=served)
