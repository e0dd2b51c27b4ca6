"""Every program an optimiser ran, with the validator's verdict on each instance it answered: the best
program found so far is read from it when optimisation stops early (the optimisers keep theirs in
local variables an early stop loses), and it is kept in the run folder for the attempts after.

A program is known by the hash of its portable state (instructions and demos, no LM), so the copies
an optimiser makes of one candidate count as one program.
"""

from __future__ import annotations

import copy
import hashlib
import json
import threading
from pathlib import Path
from typing import Any

import dspy
from pydantic import BaseModel, Field

from csp.run.results import write_json_atomic

SCOREBOARD_FILE = "scoreboard.json"


def portable_state(program: dspy.Module) -> dict[str, Any]:
    """The program's DSPy state without its LMs: what program.json stores, and what identifies a candidate."""
    state = {}
    for name, param in program.named_parameters():
        # A shallow copy without its LM: no client settings (keys) in a stored state, and the oracle's
        # engine cannot be dumped at all; the program itself may be running on other threads.
        bare = copy.copy(param)
        bare.lm = None
        state[name] = bare.dump_state()
    return state


def state_key(state: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(state, sort_keys=True, default=str).encode()).hexdigest()[:16]


class Verdict(BaseModel):
    """The validator's strict verdict on one answer of one program."""

    valid: bool
    code: str | None = None
    answer: str = ""


class Entry(BaseModel):
    """One program and its verdicts by instance id."""

    key: str
    state: dict[str, Any]
    verdicts: dict[str, Verdict] = Field(default_factory=dict)


class Best(BaseModel):
    """The best program found so far on dev: its state, dev success and per-instance rows."""

    key: str
    state: dict[str, Any]
    dev_success: float
    rows: list[dict[str, Any]]


class Scoreboard:
    """The programs run in one optimisation folder and their verdicts (shared by every copy of the program)."""

    def __init__(self, entries: dict[str, Entry] | None = None):
        self.entries: dict[str, Entry] = dict(entries or {})
        self._lock = threading.Lock()

    def __deepcopy__(self, memo: dict[int, Any]) -> Scoreboard:
        return self  # optimisers deep-copy the program; every copy reports to this one scoreboard

    @classmethod
    def load(cls, folder: Path) -> Scoreboard:
        path = folder / SCOREBOARD_FILE
        if not path.exists():
            return cls()
        data = json.loads(path.read_text())
        return cls({key: Entry.model_validate(entry) for key, entry in data.items()})

    def save(self, folder: Path) -> None:
        with self._lock:
            data = {key: entry.model_dump(mode="json") for key, entry in self.entries.items()}
        write_json_atomic(folder / SCOREBOARD_FILE, data)

    def record(self, program: dspy.Module, instance_id: str, verdict: Verdict) -> None:
        """One answer of one program, judged."""
        state = portable_state(program)
        key = state_key(state)
        with self._lock:
            entry = self.entries.setdefault(key, Entry(key=key, state=state))
            entry.verdicts[instance_id] = verdict

    def best(self, dev_ids: list[str]) -> Best | None:
        """The program with the highest success over the whole dev set (the first found among equals),
        as GEPA and MIPRO choose theirs; None when no program answered every dev instance."""
        with self._lock:
            entries = list(self.entries.values())
        best: Best | None = None
        for entry in entries:
            if not dev_ids or any(i not in entry.verdicts for i in dev_ids):
                continue
            success = sum(entry.verdicts[i].valid for i in dev_ids) / len(dev_ids)
            if best is None or success > best.dev_success:
                rows = [{"instance_id": i, "valid": entry.verdicts[i].valid, "code": entry.verdicts[i].code,
                         "answer": entry.verdicts[i].answer} for i in sorted(dev_ids)]
                best = Best(key=entry.key, state=entry.state, dev_success=success, rows=rows)
        return best
