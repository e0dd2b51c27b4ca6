"""Before the first call: how many rollouts, calls, tokens and dollars an optimisation may take, from the
optimiser's settings (rollouts, trials, demos, its budget preset) and the sizes of the prompts it sends.

Rollout counts are the optimisers' own budgets, read from DSPy where it computes them (GEPA's
`auto_budget`, MIPRO's trial count), so they are ceilings: GEPA stops earlier at a perfect train score,
bootstrapping once it has its demos. A rollout is assumed to call each predictor once (the method's
first round); a method with `max_rounds` may take up to that many times more, given as the high end.
Prompt tokens are the formatted prompts' characters / 4; replies are `optimize.reply_tokens` long.
"""

from __future__ import annotations

from typing import Any

import dspy
from dspy.adapters.chat_adapter import ChatAdapter
from pydantic import BaseModel

from csp.lm import ModelConfig, provider_of, token_price
from csp.optimize.settings import OptimizerConfig
from csp.text_tokens import CHARS_PER_TOKEN

REFLECTION_EXAMPLES = 3  # examples a reflection or proposal prompt shows (GEPA's default minibatch)


class Rollouts(BaseModel):
    """Rollouts (one run of the program on one instance) and proposer calls the optimiser's settings allow."""

    train: int = 0
    dev: int = 0
    around: int = 0  # the dev set before and after compilation
    proposer_calls: int = 0
    how: str = ""

    @property
    def total(self) -> int:
        return self.train + self.dev + self.around


class Estimate(BaseModel):
    """The estimate printed before the first call."""

    optimizer: str
    rollouts: Rollouts
    calls_per_rollout: int
    rounds_factor: int
    calls: int
    calls_high: int
    tokens_in: int
    tokens_out: int
    cost_usd: float
    cost_usd_high: float
    priced: bool
    oracle: bool
    reply_tokens: int

    def line(self) -> str:
        """The one line: rollouts, calls, tokens and dollars, and what they assume."""
        high = f"-{self.calls_high:,}" if self.calls_high != self.calls else ""
        dollars = ("$0 (the oracle: reference solver, not an LLM; calls are counted)" if self.oracle else
                   f"${self.cost_usd:,.2f}" + (f"-${self.cost_usd_high:,.2f}" if self.cost_usd_high != self.cost_usd
                                               else "") + ("" if self.priced else " (a model has no price)"))
        return (f"estimate: {self.optimizer} {self.rollouts.how}: up to {self.rollouts.total:,} rollouts "
                f"({self.rollouts.train:,} train, {self.rollouts.dev:,} dev, {self.rollouts.around:,} dev before/after) "
                f"x {self.calls_per_rollout} calls + {self.rollouts.proposer_calls:,} proposer calls = "
                f"{self.calls:,}{high} calls, ~{_short(self.tokens_in)} tokens in, ~{_short(self.tokens_out)} out "
                f"(replies of ~{self.reply_tokens} tokens), {dollars}")


def _short(n: int) -> str:
    return f"{n / 1e6:.1f}M" if n >= 1e6 else f"{n / 1e3:.0f}k" if n >= 1e4 else f"{n:,}"


def rollouts(config: OptimizerConfig, optimizer: Any, program: dspy.Module, n_train: int, n_dev: int) -> Rollouts:
    """The optimiser's rollout budget and proposer calls, from its settings and DSPy's own formulas."""
    params, kwargs = config.params(), config.compile
    n_predictors = len(program.predictors())
    around = 2 * n_dev
    if config.name == "bootstrap":
        rounds = int(params.get("max_rounds", 1))
        return Rollouts(train=n_train * rounds, around=around,
                        how=f"(up to {rounds} attempt(s) per train instance until "
                            f"{params.get('max_bootstrapped_demos', 4)} demos)")
    if config.name == "mipro":
        from dspy.teleprompt import mipro_optimizer_v2 as mipro

        zeroshot = optimizer.max_bootstrapped_demos == 0 and optimizer.max_labeled_demos == 0
        if optimizer.auto:
            n = mipro.AUTO_RUN_SETTINGS[optimizer.auto]["n"]
            valset = min(mipro.AUTO_RUN_SETTINGS[optimizer.auto]["val_size"], n_dev)
            minibatch = valset > mipro.MIN_MINIBATCH_SIZE
            trials = optimizer._set_num_trials_from_num_candidates(program, zeroshot, n)
            instruct = n if zeroshot else int(n * 0.5)
        else:
            n = int(optimizer.num_candidates or 0)
            valset, minibatch = n_dev, bool(kwargs.get("minibatch", True))
            trials, instruct = int(kwargs.get("num_trials") or 0), n
        size = int(kwargs.get("minibatch_size", min(35, n_dev)))
        steps = int(kwargs.get("minibatch_full_eval_steps", 5))
        dev = size * trials + valset * (trials // steps + 1) if minibatch else valset * (trials + 1)
        # Bootstrapped demo sets: all but the zero-shot and the labelled one, each over the train set once.
        train = max(n - 2, 0) * n_train
        # MIPRO's own estimate of its proposer's calls (MIPROv2._estimate_lm_calls): data summaries,
        # candidates per predictor, the program-aware proposer.
        data_aware, program_aware = kwargs.get("data_aware_proposer", True), kwargs.get("program_aware_proposer", True)
        proposer = 10 * bool(data_aware) + instruct * n_predictors + (n_predictors + 1) * bool(program_aware)
        how = f"({'auto=' + optimizer.auto if optimizer.auto else 'set by hand'}: {trials} trials, {n} candidates)"
        return Rollouts(train=train, dev=dev, around=around, proposer_calls=proposer, how=how)
    if config.name == "gepa":
        from dspy.teleprompt.gepa.gepa import AUTO_RUN_SETTINGS

        if optimizer.auto is not None:
            budget = optimizer.auto_budget(num_preds=n_predictors, num_candidates=AUTO_RUN_SETTINGS[optimizer.auto]["n"],
                                           valset_size=n_dev)
            how = f"(auto={optimizer.auto}: {budget:,} metric calls"
        elif optimizer.max_full_evals is not None:
            budget = optimizer.max_full_evals * (n_train + n_dev)
            how = f"(max_full_evals={optimizer.max_full_evals}"
        else:
            budget = int(optimizer.max_metric_calls)
            how = f"(max_metric_calls={budget:,}"
        stop = "; fewer once the train set is perfect" if config.stop_on_perfect_train else ""
        # Each reflective iteration rolls out the parent's minibatch and the new candidate's: one reflection
        # call per iteration at most (round-robin over predictors).
        reflections = budget // (2 * int(optimizer.reflection_minibatch_size or REFLECTION_EXAMPLES))
        return Rollouts(train=budget - n_dev, dev=n_dev, around=around, proposer_calls=reflections, how=how + stop + ")")
    raise ValueError(f"no estimate for optimizer {config.name!r}")


def _empty(annotation: Any) -> Any:
    """An input left empty: a conversation with no turns, else an empty text."""
    return dspy.History(messages=[]) if annotation is dspy.History else ""


def prompt_chars(predictor: dspy.Predict, question: str) -> int:
    """Characters of the prompt a predictor sends for a question (its other inputs empty), as ChatAdapter writes it."""
    inputs = {name: question if name == "question" else _empty(field.annotation)
              for name, field in predictor.signature.input_fields.items()}
    messages = ChatAdapter().format(predictor.signature, demos=[], inputs=inputs)
    return sum(len(str(m.get("content") or "")) for m in messages)


def estimate(config: OptimizerConfig, optimizer: Any, program: dspy.Module, roles_of: dict[str, str],
             models: dict[str, ModelConfig], proposer: ModelConfig, questions: list[str], n_train: int, n_dev: int,
             *, reply_tokens: int, max_rounds: int | None) -> Estimate:
    """Calls, tokens and dollars before the first call (see the module's docstring for what is assumed)."""
    plan = rollouts(config, optimizer, program, n_train, n_dev)
    params = config.params()
    demos = 0 if config.name == "gepa" else int(params.get("max_bootstrapped_demos", 4)) + \
        int(params.get("max_labeled_demos", 0))
    question = sum(len(q) for q in questions) / max(len(questions), 1)
    factor = max(int(max_rounds or 1), 1)
    tokens_in = tokens_out = 0
    cost, priced = 0.0, True
    per_rollout = 0
    for name, predictor in program.named_predictors():
        model = models[roles_of[name]]
        calls = plan.total
        size = prompt_chars(predictor, "x" * int(question)) / CHARS_PER_TOKEN
        t_in = int(calls * (size + demos * (question / CHARS_PER_TOKEN + reply_tokens)))
        t_out = calls * min(reply_tokens, model.max_tokens)
        tokens_in, tokens_out, per_rollout = tokens_in + t_in, tokens_out + t_out, per_rollout + 1
        dollars = token_price(model, t_in, t_out)
        priced, cost = priced and dollars is not None, cost + (dollars or 0.0)
    instructions = sum(len(p.signature.instructions) for p in program.predictors()) / max(per_rollout, 1)
    p_in = int(plan.proposer_calls * ((instructions + REFLECTION_EXAMPLES * question) / CHARS_PER_TOKEN
                                      + REFLECTION_EXAMPLES * reply_tokens))
    p_out = plan.proposer_calls * min(reply_tokens, proposer.max_tokens)
    dollars = token_price(proposer, p_in, p_out)
    priced, proposer_cost = priced and dollars is not None, dollars or 0.0
    calls = plan.total * per_rollout + plan.proposer_calls
    return Estimate(optimizer=config.name, rollouts=plan, calls_per_rollout=per_rollout, rounds_factor=factor,
                    calls=calls, calls_high=plan.total * per_rollout * factor + plan.proposer_calls,
                    tokens_in=tokens_in + p_in, tokens_out=tokens_out + p_out, cost_usd=cost + proposer_cost,
                    cost_usd_high=cost * factor + proposer_cost, priced=priced,
                    oracle=all(provider_of(m).answers_from_reference for m in [*models.values(), proposer]),
                    reply_tokens=reply_tokens)

