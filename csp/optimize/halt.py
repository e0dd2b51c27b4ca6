"""Why an optimisation stops early (its money cap, or a provider fault), and the gate that keeps every
later LM call from starting once it has.

DSPy's optimisers and `Evaluate` catch `Exception` per example and score it as a failure, so an
outage would read as a program that answers nothing. `Halted` is a `BaseException` for that reason:
it passes through their handlers (and DSPy's callback runner, which swallows `Exception`s raised by
callbacks) up to the command, which keeps what was done and says why in one line.
"""

from __future__ import annotations

import threading
from typing import Any, Literal

from dspy.utils.callback import BaseCallback
from pydantic import BaseModel

from csp.faults import Fault

StopReason = Literal["budget", "fault"]


class Halted(BaseException):  # noqa: N818 (a signal that passes through the optimisers, not an error to report)
    """Raised into the optimiser once optimisation must stop; never caught by DSPy's `except Exception`."""


class Stop(BaseModel):
    """Why optimisation stopped early: the money cap, or the first infrastructure fault (with its one line)."""

    reason: StopReason
    fault: Fault | None = None
    spent_usd: float = 0.0
    cap_usd: float | None = None

    @property
    def fatal(self) -> bool:
        """A fault every further call would meet (a rejected key, no quota, no such model)."""
        return self.fault is not None and self.fault.fatal

    def line(self) -> str:
        """What stopped it, in the words the user acts on."""
        if self.reason == "budget":
            return f"the budget of ${self.cap_usd:.4f} stopped it (spent ${self.spent_usd:.4f})"
        assert self.fault is not None
        return f"{self.fault.reason} fault: {self.fault.message}"


class Halt:
    """The latch every part of one optimisation reads: set once (the first reason wins), never cleared."""

    def __init__(self) -> None:
        self._stop: Stop | None = None
        self._lock = threading.Lock()

    @property
    def stop(self) -> Stop | None:
        return self._stop

    def budget(self, spent_usd: float, cap_usd: float) -> None:
        """The money cap was reached."""
        self._set(Stop(reason="budget", spent_usd=spent_usd, cap_usd=cap_usd))

    def fault(self, fault: Fault) -> None:
        """An infrastructure fault ended a call after its retries."""
        self._set(Stop(reason="fault", fault=fault))

    def _set(self, stop: Stop) -> None:
        with self._lock:
            if self._stop is None:
                self._stop = stop


class CallGate(BaseCallback):
    """Refuses to start any LM call once the latch is set, so at most the calls already in flight finish."""

    def __init__(self, halt: Halt):
        self.halt = halt

    def on_lm_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        if self.halt.stop is not None:
            raise Halted(self.halt.stop.line())
