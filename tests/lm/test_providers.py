"""A provider is one module: a Provider subclass registered by name, which a model config selects with `provider:`."""

from __future__ import annotations

import dspy
import pytest
from pydantic import ValidationError

from csp.lm import ModelConfig, Provider, describe, provider_names, register_provider, token_price
from csp.oracle.engine import OracleEngine
from csp.run.evaluate import Evaluator
from csp.run.evaluation import Evaluation
from csp.tasks.base import Instance, Task
from csp.testing.settings import settings_for


class CountingEngine(OracleEngine):
    """The reference solver's answers, each request counted."""

    requests = 0

    def complete(self, request):
        CountingEngine.requests += 1
        return super().complete(request)


@register_provider("replay")
class ReplayProvider(Provider):
    """A provider defined outside csp: it answers from the reference solver through an engine of its own."""

    answers_from_reference = True

    def build(self, config: ModelConfig, *, task: Task | None, instances: list[Instance], variant: str) -> dspy.LM:
        assert task is not None
        return dspy.LM(f"replay/{task.name}", engine=CountingEngine(task, instances, variant=variant), cache=False,
                       num_retries=0)

    def describe(self, config: ModelConfig) -> str:
        return "replay of the reference solver"


REPLAY = ("+task=gridworld", "model=oracle", "model.id=replay", "model.name=replay", "model.provider=replay")


def test_a_provider_registered_in_a_test_module_runs_an_instance(tmp_path):
    assert provider_names()[:2] == ["litellm", "oracle"] and "replay" in provider_names()
    before = CountingEngine.requests
    settings = settings_for(*REPLAY, "ids=[t1_00]", "runner.progress=false")
    [record] = Evaluation(settings, tmp_path).run()
    assert record.success_strict and record.error is None and record.model == "replay"
    assert CountingEngine.requests - before == record.lm_calls > 0
    assert {s.provider for s in record.call_settings.values()} == {"replay"}


def test_the_run_labels_a_role_an_oracle_role_as_its_provider_answers(monkeypatch):
    assert Evaluator(settings_for(*REPLAY)).is_oracle
    monkeypatch.setattr(ReplayProvider, "answers_from_reference", False)
    assert not Evaluator(settings_for(*REPLAY)).is_oracle


def test_the_provider_answers_how_the_model_is_named_and_priced(monkeypatch):
    config = ModelConfig(id="replay", provider="replay", name="replay", input_cost_per_token=1.0,
                         output_cost_per_token=1.0)
    assert describe(config) == "replay of the reference solver"
    assert token_price(config, 10, 10) == 0.0  # a provider that costs nothing is never billed, whatever the config says
    monkeypatch.setattr(ReplayProvider, "costs_money", True)
    assert token_price(config, 10, 10) == 20.0


def test_a_config_naming_no_registered_provider_is_refused():
    with pytest.raises(ValidationError, match="unknown provider 'nowhere'; the registered providers are litellm"):
        ModelConfig(id="x", provider="nowhere", name="x")


def test_a_provider_name_is_registered_once():
    with pytest.raises(ValueError, match="provider 'replay' is already registered"):
        register_provider("replay")(type("Again", (Provider,), {}))
