"""The model preflight: each rule refuses exactly the setting that breaks it, in one line, before any call."""

import pytest
from wire_support import settings_for

from csp.lm.check import ModelRejected, check_run_models

SHIPPED = ["claude", "claude35", "gpt4o", "local", "mistral_large", "oracle"]


def preflight(*overrides):
    return check_run_models(settings_for("+task=gridworld", *overrides))


@pytest.mark.parametrize("config", SHIPPED)
def test_no_shipped_config_trips_it(config):
    warnings = preflight(f"model={config}")
    if config == "local":  # a local server's model has no price until its config sets one
        assert len(warnings) == 1 and warnings[0].startswith("warning: model local (openai/local-model) has no price")
    else:
        assert warnings == []


@pytest.mark.parametrize("overrides, message", [
    (["model=claude", "model.temperature=0.5"],
     "model.temperature=0.5 is not accepted by anthropic/claude-sonnet-5-5: LiteLLM's model metadata says it takes "
     "only temperature=1"),
    (["model=claude", "model.max_tokens=200000"],
     "model.max_tokens=200000 is above anthropic/claude-sonnet-5-5's output limit: it accepts at most 128000"),
    (["model=claude35", "model.max_tokens=8193"],  # the limit its config states, LiteLLM's map lacking the model
     "model.max_tokens=8193 is above anthropic/claude-3-5-sonnet-20241022's output limit: it accepts at most 8192"),
    (["model=claude", "model.name=anthropic/claude-sonnet-9-9"],
     "model.name=anthropic/claude-sonnet-9-9: unknown model name; LiteLLM's model metadata has no anthropic model "
     "'claude-sonnet-9-9'"),
    (["model=gpt4o", "model.name=acme/planner-1"], "model.name=acme/planner-1: LiteLLM knows no provider for it"),
    (["model=mistral_large", "model.logprobs=true"],
     "model.logprobs=true is not accepted by mistral/mistral-large-latest: LiteLLM lists no logprobs parameter"),
    (["model=claude35", "method=saycan", "method.scoring=logprobs"],
     "method.scoring=logprobs needs log-probabilities, which anthropic/claude-3-5-sonnet-20241022 does not return"),
    (["model=gpt4o", "model.name=openai/o3-mini"],
     "model.name=openai/o3-mini refuses a call parameter (LiteLLM): O-series models don't support temperature=0.0"),
    (["model=local", "runner.max_cost_usd=1"],
     "runner.max_cost_usd=1 cannot be enforced: model local (openai/local-model) has no price"),
    (["model=gpt4o", "model.steer=local", "runner.max_cost_usd=1"],
     "runner.max_cost_usd=1 cannot be enforced: model local (openai/local-model) has no price; set "
     "input_cost_per_token and output_cost_per_token in conf/model/local.yaml"),
])
def test_a_setting_the_model_refuses_stops_the_run_in_one_line(overrides, message):
    with pytest.raises(ModelRejected) as caught:
        preflight(*overrides)
    assert message in str(caught.value) and "\n" not in str(caught.value)


@pytest.mark.parametrize("overrides", [
    ["model=claude", "model.temperature=1"],
    ["model=claude", "model.max_tokens=128000"],
    ["model=gpt4o", "model.logprobs=true"],
    ["model=gpt4o", "method=saycan", "method.scoring=logprobs"],
    ["model=oracle", "model.steer=claude35", "method=saycan", "method.scoring=logprobs"],  # SayCan asks the task role
    # Prices registered with LiteLLM last for the process, so models priced here get names of their own.
    ["model=local", "model.name=openai/priced-local-model", "runner.max_cost_usd=1",
     "model.input_cost_per_token=1e-7", "model.output_cost_per_token=2e-7"],
    ["model=local", "runner.max_cost_usd=1", "model.task=gpt4o", "model.check=gpt4o", "model.steer=gpt4o"],
    ["model=claude", "model.name=anthropic/claude-sonnet-9-8", "model.input_cost_per_token=1e-6",
     "model.output_cost_per_token=5e-6"],  # a model LiteLLM does not list yet, used with its prices
])
def test_the_nearest_accepted_setting_passes(overrides):
    assert all("no price" not in line for line in preflight(*overrides))
