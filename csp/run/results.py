"""The results file of a run: one JSON line per finished instance, appended atomically."""

from __future__ import annotations

import fcntl
import json
import os
import threading
from datetime import datetime
from pathlib import Path
from typing import Any

from pydantic import BaseModel, Field

from csp.faults import Fault
from csp.lm.usage import CallSettings
from csp.oracle.unsolved import Unsolved
from csp.provenance import LoadedProgram, RoleModel
from csp.run.external import RecordedOrigin
from csp.tasks.base import Verdict
from csp.tasks.store import BenchmarkId

RESULTS_FILE = "results.jsonl"


class ResultRecord(BaseModel):
    """Everything one instance's evaluation produced, except the transcript (kept beside it)."""

    instance_id: str
    task: str
    tier: int
    split: str
    source: str | None = Field(default=None, description="the file an imported instance came from (instance-17.pddl)")
    variant: str = Field(default="plain", description="the prompt vocabulary: plain, or mystery (renamed words)")
    method: str
    model: str
    is_oracle: bool = Field(description="true when any role's answers came from the oracle, not an LLM")
    roles: dict[str, RoleModel] = Field(default_factory=dict, description="each role's model (task, check, "
                                        "steer); empty in results written before roles were recorded")
    method_label: str | None = Field(default=None, description="the method with every behaviour-changing "
                                     "setting (csp[use_checker=false]); None in older results")
    program: LoadedProgram | None = Field(default=None, description="the compiled program loaded, with provenance")
    finished_at: datetime | None = Field(default=None, description="when the instance finished (UTC)")
    strict: Verdict
    paper: Verdict
    success_strict: bool
    success_paper: bool
    ratio: float | None = Field(default=None, description="plan cost over the reference cost, when valid")
    rounds: int = 0
    stop_reason: str = ""
    lm_calls: int = 0
    tokens_in: int = 0
    tokens_out: int = 0
    cost_usd: float = Field(default=0.0, description="real spend: calls the provider served, not the cache")
    cached_calls: int = Field(default=0, description="calls DSPy's cache answered (free, not in lm_calls)")
    cached_tokens_in: int = 0
    cached_tokens_out: int = 0
    cached_cost_usd: float = Field(default=0.0, description="what the cache-answered calls cost when first made")
    call_settings: dict[str, CallSettings] = Field(default_factory=dict, description="each role's effective "
                                                   "call settings; empty in results written before they were")
    seconds: float = 0.0
    timing: dict[str, float] = Field(default_factory=dict)
    error: str | None = Field(default=None, description="why the instance failed outside the plan: the fault's message")
    fault: Fault | None = Field(default=None, description="the fault that ended it: a model fault (evaluated, "
                                "failed) or an infrastructure fault (not evaluated; a resumed run tries it again)")
    benchmark_version: int | None = Field(default=None, description="the task spec's benchmark version")
    instances_hash: str | None = Field(default=None, description="hash of the split's instance set")
    isolation: str | None = Field(default=None, description="how its programs were isolated (csp.sandbox."
                                  "isolation_label, e.g. bwrap+seccomp+cgroup-v1); None before it was recorded")
    recorded: RecordedOrigin | None = Field(default=None, description="an answer recorded elsewhere and judged "
                                            "here (not run here: no tokens, no cost); None for runs made here")
    unsolved: Unsolved | None = Field(default=None, description="why the step-wise oracle did not solve it: "
                                      "proven within the step limit or not (harness-side; None elsewhere)")
    extra: dict[str, Any] = Field(default_factory=dict)

    @property
    def evaluated(self) -> bool:
        """Whether this is a result: anything but an infrastructure fault (which says nothing of the model)."""
        return self.fault is None or not self.fault.is_infrastructure

    def benchmark(self) -> BenchmarkId:
        """The benchmark this result belongs to."""
        return BenchmarkId(task=self.task, version=self.benchmark_version, instances_hash=self.instances_hash)


class ResultsFile:
    """Append-only results with exactly-once semantics across crashes and restarts.

    Each record is one `write` of a complete line under an exclusive lock, flushed and fsynced,
    so a killed run leaves at most a partial last line; reading ignores such a line and the
    next append starts on a fresh line.
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self.unreadable: list[int] = []  # line numbers (1-based) the latest read could not read as a result

    def lines(self) -> list[ResultRecord]:
        """Every complete line, in order: an instance appears once per attempt that ended."""
        self.unreadable = []
        if not self.path.exists():
            return []
        records: list[ResultRecord] = []
        seen: set[str] = set()
        for number, line in enumerate(self.path.read_text(errors="replace").splitlines(), start=1):
            if line in seen or not line.strip():
                continue  # the same line twice is one attempt
            seen.add(line)
            try:
                records.append(ResultRecord.model_validate_json(line))
            except ValueError:
                # A partial line from a killed run, or an edit: left in the file as it is (nothing is
                # rewritten), counted so the user is told; its instance is not finished and runs again.
                self.unreadable.append(number)
        return records

    def unreadable_warning(self) -> str | None:
        """One warning line naming the lines the latest read skipped, or None when every line was read."""
        if not self.unreadable:
            return None
        count = len(self.unreadable)
        numbers = ", ".join(map(str, self.unreadable[:10])) + (" ..." if count > 10 else "")
        lines = f"line {numbers}" if count == 1 else f"{count} lines ({numbers})"
        return (f"{self.path}: skipped unreadable {lines}: cut by a killed run or not a result line; "
                "the file is left as it is")

    def read(self) -> list[ResultRecord]:
        """One record per instance: its first evaluated result, else (only infrastructure faults) its latest fault."""
        records: dict[str, ResultRecord] = {}
        for record in self.lines():
            held = records.get(record.instance_id)
            if held is None or not held.evaluated:
                records[record.instance_id] = record
        return list(records.values())

    def finished_ids(self) -> set[str]:
        """The instances with a result; those that only met infrastructure faults are still to do."""
        return {r.instance_id for r in self.read() if r.evaluated}

    def spent_usd(self, ids: set[str] | None = None) -> float:
        """What every attempt recorded here spent, faulted attempts included (they were paid for)."""
        return sum(r.cost_usd for r in self.lines() if ids is None or r.instance_id in ids)

    def append(self, record: ResultRecord) -> None:
        line = (record.model_dump_json() + "\n").encode()
        with self._lock, open(self.path, "ab+") as handle:
            fcntl.flock(handle, fcntl.LOCK_EX)
            try:
                handle.seek(0, os.SEEK_END)
                if handle.tell() > 0:
                    handle.seek(-1, os.SEEK_END)
                    if handle.read(1) != b"\n":
                        line = b"\n" + line  # close a partial line left by a crash
                handle.write(line)
                handle.flush()
                os.fsync(handle.fileno())
            finally:
                fcntl.flock(handle, fcntl.LOCK_UN)


def write_json_atomic(path: Path, data: Any) -> None:
    """Write JSON through a temporary file and a rename, so readers never see half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(data, indent=1, default=str))
    os.replace(tmp, path)
