"""Every LM call of an optimisation priced: calls, tokens and dollars per role and per phase, with calls
DSPy's cache answered counted apart and free, as a run counts them (csp.lm.usage_of).

Roles are the method's (task, check, steer) and the `proposer` (MIPRO's instruction proposer, GEPA's
reflection model). Phases: `dev_before` and `dev_after` (the dev set measured around compilation) and,
inside compilation, `bootstrapping` (rollouts on train that collect demos), `proposing` (MIPRO's
proposer), `reflecting` (GEPA's reflection calls and its rollouts on train that it reflects on) and
`evaluating` (rollouts on dev that score candidates).
"""

from __future__ import annotations

import threading
from typing import Any, Literal

from dspy.utils.callback import BaseCallback
from pydantic import BaseModel, Field

from csp.context import evaluated_instance
from csp.faults import classify
from csp.lm import call_origin, usage_of
from csp.lm.usage import Usage
from csp.optimize.budget import CostCap
from csp.optimize.halt import Halt

Phase = Literal["dev_before", "bootstrapping", "proposing", "reflecting", "evaluating", "dev_after"]
PHASES: tuple[Phase, ...] = ("dev_before", "bootstrapping", "proposing", "reflecting", "evaluating", "dev_after")
Stage = Literal["dev_before", "compile", "dev_after"]
ROLE_ORDER = ("task", "check", "steer", "proposer")


def add(total: Usage, more: Usage) -> Usage:
    """The sum of two usages (a new object)."""
    return Usage(**{name: getattr(total, name) + getattr(more, name) for name in Usage.model_fields})


class UsageCell(BaseModel):
    """What one role spent in one phase."""

    role: str
    phase: str
    usage: Usage


class UsageTable(BaseModel):
    """Usage per (role, phase) cell, with its totals by role, by phase and overall."""

    cells: list[UsageCell] = Field(default_factory=list)

    def add(self, role: str, phase: str, usage: Usage) -> None:
        for cell in self.cells:
            if (cell.role, cell.phase) == (role, phase):
                cell.usage = add(cell.usage, usage)
                return
        self.cells.append(UsageCell(role=role, phase=phase, usage=usage))

    def merged(self, other: UsageTable) -> UsageTable:
        """This table plus another's cells (an earlier attempt's)."""
        table = UsageTable(cells=[c.model_copy(deep=True) for c in self.cells])
        for cell in other.cells:
            table.add(cell.role, cell.phase, cell.usage)
        return table

    def total(self) -> Usage:
        result = Usage()
        for cell in self.cells:
            result = add(result, cell.usage)
        return result

    def by(self, key: Literal["role", "phase"]) -> dict[str, Usage]:
        """Totals per role or per phase, in the order reports show them."""
        order = ROLE_ORDER if key == "role" else PHASES
        totals: dict[str, Usage] = {}
        for cell in self.cells:
            name = getattr(cell, key)
            totals[name] = add(totals.get(name, Usage()), cell.usage)
        return dict(sorted(totals.items(), key=lambda kv: order.index(kv[0]) if kv[0] in order else len(order)))


class Ledger(BaseCallback):
    """A DSPy callback on every LM call of one optimisation: prices it into its (role, phase) cell, adds its
    cost to the cap, and latches the first infrastructure fault a call ends with (even one the optimiser
    would swallow, such as a failed instruction proposal)."""

    def __init__(self, *, optimizer: str, dev_ids: set[str], cap: CostCap, halt: Halt):
        self.optimizer = optimizer
        self.dev_ids = dev_ids
        self.cap = cap
        self.halt = halt
        self.stage: Stage = "dev_before"  # set by the command between its stages (they never overlap)
        self.table = UsageTable()
        self._lms: dict[str, Any] = {}
        self._counted: set[str] = set()
        self._lock = threading.Lock()
        self._drained = threading.Condition()

    def on_lm_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        with self._drained:
            self._lms[call_id] = instance

    def on_lm_end(self, call_id: str, outputs: Any, exception: BaseException | None = None) -> None:
        try:
            self._end(call_id, outputs, exception)
        finally:
            with self._drained:
                self._lms.pop(call_id, None)
                self._drained.notify_all()

    def in_flight(self) -> int:
        return len(self._lms)

    def drain(self, timeout_s: float) -> int:
        """Wait for the calls still in flight (an optimiser's other threads after a stop) to end and be
        counted; the number still in flight after `timeout_s`."""
        with self._drained:
            self._drained.wait_for(lambda: not self._lms, timeout=timeout_s)
            return len(self._lms)

    def _end(self, call_id: str, outputs: Any, exception: BaseException | None) -> None:
        lm = self._lms.get(call_id)
        if lm is None:
            return
        role = str(getattr(lm, "role", None) or "task")
        if exception is not None and isinstance(exception, Exception):
            config = getattr(lm, "config", None)
            fault = classify(exception, call_origin(config, role) if config is not None else None)
            if fault.is_infrastructure:
                self.halt.fault(fault)
        entries = self._own_entries(lm, outputs)
        if not entries:
            return
        usage = usage_of(entries)
        with self._lock:
            self.table.add(role, self.phase(role), usage)
        self.cap.add(usage.cost_usd)  # a call DSPy's cache answered costs nothing

    def _own_entries(self, lm: Any, outputs: Any) -> list[dict[str, Any]]:
        """The history entries this call added. Threads share an LM and its history, so an entry is taken
        by the call whose outputs it holds; any other uncounted entry waits for its own call's end."""
        with self._lock:
            fresh = [e for e in list(getattr(lm, "history", [])) if e.get("uuid") not in self._counted]
            own = [e for e in fresh if e.get("outputs") is outputs] or (fresh if outputs is not None else [])
            self._counted.update(str(e.get("uuid")) for e in own)
        return own

    def phase(self, role: str) -> Phase:
        """The phase a call belongs to: the command's stage, or within compilation, who asks and about what."""
        if self.stage != "compile":
            return self.stage
        gepa = self.optimizer == "gepa"
        if role == "proposer":
            return "reflecting" if gepa else "proposing"
        instance = evaluated_instance()
        if instance is not None and instance.id in self.dev_ids:
            return "evaluating"
        return "reflecting" if gepa else "bootstrapping"
