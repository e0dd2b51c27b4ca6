"""A live progress bar for runs: solved, failed and not-evaluated counts and money spent, on stderr."""

from __future__ import annotations

import sys
from types import TracebackType

from rich.console import Console
from rich.markup import escape
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    ProgressColumn,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)
from rich.table import Column

from csp.run.results import ResultRecord

# Columns kept whole: N/M (7), the counts and spend (~44 with "not evaluated"), elapsed and remaining time
# (7 each) and the gaps between the six columns.
_FIXED_WIDTH = 7 + 44 + 7 + 7 + 6
_TITLE_KEPT = 60  # the title's width kept before the bar gets any room
_MIN_BAR = 10


class RunProgress:
    """Context manager around a rich progress bar; silent when disabled or there is nothing to do."""

    def __init__(self, total: int, *, enabled: bool = True, label: str = "run", console: Console | None = None):
        self.enabled = enabled and total > 0
        self.solved = self.failed = self.errors = 0
        self.label = label
        console = console or Console(file=sys.stderr)
        # The counts, the spend and both times are what the bar is read for: they keep their width, and on a
        # narrow terminal the title is cut (with an ellipsis) and the bar goes (the N/M count says as much).
        room = console.width - _FIXED_WIDTH
        bar = room - min(len(label), _TITLE_KEPT) - 1 if room - min(len(label), _TITLE_KEPT) - 1 >= _MIN_BAR else 0
        title = max(min(len(label), room - (bar + 1 if bar else 0)), 8)
        columns: list[ProgressColumn] = [
            TextColumn("[bold]{task.description}",
                       table_column=Column(width=title, no_wrap=True, overflow="ellipsis"))]
        if bar:
            columns.append(BarColumn(bar_width=min(bar, 40)))
        columns += [
            MofNCompleteColumn(table_column=Column(no_wrap=True)),
            TextColumn("[green]solved {task.fields[solved]}[/] [red]failed {task.fields[failed]}[/]"
                       " {task.fields[errors]} [cyan]${task.fields[cost]:.4f}[/]", table_column=Column(no_wrap=True)),
            TimeElapsedColumn(table_column=Column(no_wrap=True, min_width=7)),
            TimeRemainingColumn(table_column=Column(no_wrap=True, min_width=7))]
        self._progress = Progress(*columns, console=console, disable=not self.enabled, transient=False)
        # The label is text, not markup: a method label's `[use_checker=false]` is not a style.
        self._task = self._progress.add_task(escape(label), total=total, solved=0, failed=0, errors="", cost=0.0)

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
