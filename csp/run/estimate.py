"""What an instance is expected to cost before any has finished: the prompt's size and each role's output
limit, at the role's prices, for every call the method may make.

Deliberately on the high side (every reply at its full output limit), so the first wave of a capped run
reserves more than it will likely spend; once an instance finishes, the budget uses the real mean.
"""

from __future__ import annotations

import dspy

from csp.lm import ModelConfig, model_facts
from csp.methods import role_of

# Prompt text per token, as a rough rule for English and code (no tokenizer is fetched offline).
CHARS_PER_TOKEN = 4
# The signature's instructions and DSPy's field framing around the question, in tokens.
FRAMING_TOKENS = 600


def call_price(config: ModelConfig, tokens_in: int, tokens_out: int) -> float:
    """One call's price at the config's prices, else LiteLLM's map (0 for the oracle or an unpriced model)."""
    if config.is_oracle:
        return 0.0
    facts = {**model_facts(config), **config.prices()}
    return (tokens_in * float(facts.get("input_cost_per_token") or 0.0)
            + tokens_out * float(facts.get("output_cost_per_token") or 0.0))


def first_instance_estimate(roles: dict[str, ModelConfig], program: dspy.Module, prompt: str) -> float:
    """Dollars one instance may cost: each predictor called once per round, every reply at its output limit."""
    rounds = int(getattr(program, "max_rounds", 1) or 1)
    tokens_in = len(prompt) // CHARS_PER_TOKEN + FRAMING_TOKENS
    total = 0.0
    for name, _predictor in program.named_predictors():
        config = roles[role_of(program, name)]
        total += call_price(config, tokens_in, config.max_tokens)
    return rounds * total
