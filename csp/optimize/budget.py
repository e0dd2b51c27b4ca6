"""`optimize.max_cost_usd`: the money an optimisation may spend, counted across its attempts (a resumed
folder starts from what earlier attempts spent), and the refusal of a cap no price can enforce."""

from __future__ import annotations

import threading

from csp.errors import UsageError
from csp.lm import ModelConfig, provider_of
from csp.lm.check import facts
from csp.optimize.halt import Halt


class CostCap:
    """Adds each call's cost as it ends; sets the halt latch once the cap is reached."""

    def __init__(self, cap_usd: float | None, halt: Halt, *, spent_before: float = 0.0):
        self.cap = cap_usd
        self.halt = halt
        self.spent = spent_before
        self._lock = threading.Lock()
        self._check()

    @property
    def exhausted(self) -> bool:
        return self.cap is not None and self.spent >= self.cap

    def add(self, usd: float) -> None:
        with self._lock:
            self.spent += usd
        self._check()

    def _check(self) -> None:
        if self.cap is not None and self.exhausted:
            self.halt.budget(self.spent, self.cap)


def check_priced(cap_usd: float | None, models: dict[str, ModelConfig]) -> None:
    """Refuse a cap when a model it must count has no price (its calls would count as $0)."""
    if cap_usd is None:
        return
    for role, config in models.items():
        if not provider_of(config).costs_money:
            continue
        f = facts(config.name)  # after build_lm/check_model registered the config's own prices
        if not (f.known and f.priced) and not (config.input_cost_per_token is not None
                                               and config.output_cost_per_token is not None):
            raise UsageError(f"optimize.max_cost_usd={cap_usd:g} cannot be enforced: the {role} model "
                             f"{config.id} ({config.name}) has no price; set its input_cost_per_token and "
                             "output_cost_per_token")
