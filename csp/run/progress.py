"""A live progress bar for runs: solved, failed and not-evaluated counts and money spent, on stderr."""

from __future__ import annotations

import sys
from types import TracebackType

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

from csp.run.results import ResultRecord


class RunProgress:
    """Context manager around a rich progress bar; silent when disabled or there is nothing to do."""

    def __init__(self, total: int, *, enabled: bool = True, label: str = "run"):
        self.enabled = enabled and total > 0
        self.solved = self.failed = self.errors = 0
        self.label = label
        self._progress = Progress(
            TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
            TextColumn("[green]solved {task.fields[solved]}[/] [red]failed {task.fields[failed]}[/]"
                       " {task.fields[errors]} [cyan]${task.fields[cost]:.4f}[/]"),
            TimeElapsedColumn(), TimeRemainingColumn(),
            console=Console(file=sys.stderr), disable=not self.enabled, transient=False)
        self._task = self._progress.add_task(label, total=total, solved=0, failed=0, errors="", cost=0.0)

    def __enter__(self) -> RunProgress:
        self._progress.start()
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self._progress.stop()

    def advance(self, record: ResultRecord, spent_usd: float) -> None:
        if not record.evaluated:  # an infrastructure fault: neither solved nor failed
            self.errors += 1
        elif record.success_strict:
            self.solved += 1
        else:
            self.failed += 1
        errors = f"[yellow]not evaluated {self.errors}[/]" if self.errors else ""
        self._progress.update(self._task, advance=1, solved=self.solved, failed=self.failed, errors=errors,
                              cost=spent_usd)
