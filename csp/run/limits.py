"""What every worker of a run shares: one LM rate limiter, the money budget and its meter, the LM-time clock."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

from dspy.utils.callback import BaseCallback

from csp.lm import real_cost


class SlotGate:
    """Hands out LM request start times `interval` apart; the one place the `max_rpm` spacing is decided.

    A thread run asks it directly; a Ray run asks one copy of it running as an actor, so the limit
    holds across every worker process of the cluster.
    """

    def __init__(self, max_rpm: float):
        self.interval = 60.0 / max_rpm
        self._next = time.monotonic()
        self._lock = threading.Lock()

    def wait_s(self) -> float:
        """Reserve the next free slot; how long the caller must wait for it."""
        with self._lock:
            now = time.monotonic()
            slot = max(now, self._next)
            self._next = slot + self.interval
        return slot - now


class RateLimiter(BaseCallback):
    """Holds each LM request until its slot: at most `max_rpm` requests per minute for the whole run."""

    def __init__(self, wait_s: Callable[[], float]):
        self._wait_s = wait_s  # SlotGate.wait_s, or a call to the run's SlotGate actor

    def on_lm_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        delay = self._wait_s()
        if delay > 0:
            time.sleep(delay)


class CallTimer(BaseCallback):
    """Measures wall time spent inside LM calls, per thread, so phases outside the LM are known."""

    def __init__(self) -> None:
        self._starts: dict[str, float] = {}
        self._local = threading.local()

    def on_lm_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        self._starts[call_id] = time.perf_counter()

    def on_lm_end(self, call_id: str, outputs: Any, exception: BaseException | None = None) -> None:
        start = self._starts.pop(call_id, None)
        if start is not None:
            self._local.total = getattr(self._local, "total", 0.0) + time.perf_counter() - start

    def take(self) -> float:
        """The LM seconds this thread accumulated since the last take."""
        total: float = getattr(self._local, "total", 0.0)
        self._local.total = 0.0
        return total


class Budget:
    """Money spent so far, and which instances may still start under the cap.

    Spending is metered per call as it ends (CostMeter), so it includes the instances in flight. An
    instance starts only while what is spent, plus an estimate for each instance in flight and for the
    new one, stays within the cap (with none in flight, one starts while anything is left): the cap is
    passed by at most what the instances already in flight spend beyond their estimates. The estimate
    is the mean cost of the instances finished so far, or, before the first finishes, one from the
    prompt's size and the output limit (csp.run.estimate).
    """

    def __init__(self, cap_usd: float | None, spent: float = 0.0, *, first_estimate_usd: float = 0.0):
        self.cap = cap_usd
        self.spent = spent
        self.first_estimate = first_estimate_usd
        self.in_flight = 0
        self.started = 0
        self._finished_costs: list[float] = []
        self._lock = threading.Lock()

    def add(self, usd: float) -> None:
        with self._lock:
            self.spent += usd

    def estimate(self) -> float:
        """What one more instance is expected to cost."""
        costs = self._finished_costs
        return sum(costs) / len(costs) if costs else self.first_estimate

    def admits(self) -> bool:
        """Whether one more instance may start now."""
        if self.cap is None:
            return True
        with self._lock:
            if self.spent >= self.cap:
                return False
            return self.in_flight == 0 or self.spent + (self.in_flight + 1) * self.estimate() <= self.cap

    def start(self) -> None:
        """An instance started."""
        with self._lock:
            self.in_flight += 1
            self.started += 1

    def finish(self, cost_usd: float) -> None:
        """An instance ended, having cost `cost_usd`."""
        with self._lock:
            self.in_flight = max(self.in_flight - 1, 0)
            self._finished_costs.append(cost_usd)

    @property
    def exhausted(self) -> bool:
        return self.cap is not None and self.spent >= self.cap


class CostMeter(BaseCallback):
    """Adds each LM call's cost to the budget as the call ends, so in-flight spending counts at once."""

    def __init__(self, budget: Budget):
        self.budget = budget
        self._lms: dict[str, Any] = {}
        self._counted: set[str] = set()
        self._lock = threading.Lock()

    def on_lm_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        self._lms[call_id] = instance

    def on_lm_end(self, call_id: str, outputs: Any, exception: BaseException | None = None) -> None:
        lm = self._lms.pop(call_id, None)
        if lm is None:
            return
        cost = 0.0
        with self._lock:
            # History entries by uuid, so calls a method makes in parallel are each counted once.
            for entry in list(getattr(lm, "history", [])):
                key = entry.get("uuid")
                if key and key not in self._counted:
                    self._counted.add(key)
                    cost += real_cost(entry)  # a call DSPy's cache answered spent nothing
        self.budget.add(cost)

