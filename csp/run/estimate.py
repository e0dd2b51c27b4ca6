"""What an instance is expected to cost before any has finished: the prompt's size and each role's output
limit, at the role's prices, for every call the method may make.

Deliberately on the high side (every reply at its full output limit), so the first wave of a capped run
reserves more than it will likely spend; once an instance finishes, the budget uses the real mean.
"""

from __future__ import annotations

import dspy

from csp.lm import ModelConfig, token_price
from csp.methods import role_of
from csp.text_tokens import CHARS_PER_TOKEN

# The signature's instructions and DSPy's field framing around the question, in tokens.
FRAMING_TOKENS = 600


def first_instance_estimate(roles: dict[str, ModelConfig], program: dspy.Module, prompt: str) -> float:
    """Dollars one instance may cost: each predictor called once per round, every reply at its output limit."""
    rounds = int(getattr(program, "max_rounds", 1) or 1)
    tokens_in = len(prompt) // CHARS_PER_TOKEN + FRAMING_TOKENS
    total = 0.0
    for name, _predictor in program.named_predictors():
        config = roles[role_of(program, name)]
        total += token_price(config, tokens_in, config.max_tokens) or 0.0  # an unpriced model counts as $0
    return rounds * total
