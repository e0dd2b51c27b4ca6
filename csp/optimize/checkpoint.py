"""An optimisation folder's own record (`progress.json`): what is being optimised (a folder resumes only
that), each attempt with its status, stop and usage, and the dev set measured before compilation, so
re-running the same command after a stop continues instead of starting over."""

from __future__ import annotations

import json
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, Field

from csp.errors import UsageError
from csp.optimize.accounting import UsageTable
from csp.optimize.halt import Stop
from csp.run.results import write_json_atomic

PROGRESS_FILE = "progress.json"
Status = Literal["running", "finished", "stopped"]


class Identity(BaseModel):
    """What an optimisation folder holds: a different one stops with one line naming the difference."""

    task: str
    method: dict[str, Any]
    optimizer: dict[str, Any]
    models: dict[str, str] = Field(description="each role's model config id and model string, and the proposer's")
    train_ids: list[str]
    dev_ids: list[str]
    variant: str = "plain"
    seed: int = 0


class DevResult(BaseModel):
    """Strict success on the dev set, with each instance's verdict and answer."""

    success: float
    rows: list[dict[str, Any]]


class Attempt(BaseModel):
    """One invocation of the command on the folder."""

    started: datetime
    ended: datetime | None = None
    status: Status = "running"
    stop: Stop | None = None
    usage: UsageTable = Field(default_factory=UsageTable)
    seconds: float = 0.0


class Progress(BaseModel):
    """The folder's record across attempts."""

    identity: Identity
    attempts: list[Attempt] = Field(default_factory=list)
    before: DevResult | None = None

    @property
    def status(self) -> Status:
        return self.attempts[-1].status if self.attempts else "running"

    def usage(self) -> UsageTable:
        """Every attempt's usage, per role and phase."""
        table = UsageTable()
        for attempt in self.attempts:
            table = table.merged(attempt.usage)
        return table

    def spent(self) -> float:
        return self.usage().total().cost_usd

    def seconds(self) -> float:
        return sum(a.seconds for a in self.attempts)


class Checkpoint:
    """Reads and writes one folder's progress.json."""

    def __init__(self, folder: Path, progress: Progress):
        self.folder = folder
        self.progress = progress

    @classmethod
    def open(cls, folder: Path, identity: Identity) -> Checkpoint:
        """The folder's progress, or a new one; UsageError when the folder holds another optimisation."""
        path = folder / PROGRESS_FILE
        if not path.exists():
            return cls(folder, Progress(identity=identity))
        progress = Progress.model_validate(json.loads(path.read_text()))
        if progress.identity != identity:
            theirs, ours = progress.identity.model_dump(), identity.model_dump()
            key = next(k for k in ours if theirs.get(k) != ours[k])
            raise UsageError(f"{folder} holds another optimisation ({key}: {_brief(theirs.get(key))}, this one "
                             f"{_brief(ours[key])}); use another hydra.run.dir")
        return cls(folder, progress)

    def begin(self) -> Attempt:
        attempt = Attempt(started=datetime.now(UTC))
        self.progress.attempts.append(attempt)
        self.save()
        return attempt

    def save(self) -> None:
        self.folder.mkdir(parents=True, exist_ok=True)
        write_json_atomic(self.folder / PROGRESS_FILE, self.progress.model_dump(mode="json"))


def _brief(value: Any) -> str:
    text = json.dumps(value, default=str)
    return text if len(text) <= 120 else text[:117] + "..."

