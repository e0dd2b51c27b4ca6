"""The progress bar keeps its counts, spend and both times whole on a narrow terminal (the title gives
way), and shows a method label's brackets as text."""

from __future__ import annotations

import io
import re

import pytest
from rich.console import Console

from csp.run.progress import RunProgress
from csp.run.results import ResultRecord
from csp.tasks.base import Verdict

LABEL = "gridworld · csp[use_checker=false,max_rounds=5] · gpt4o"


def record(ok: bool) -> ResultRecord:
    verdict = Verdict.ok() if ok else Verdict.fail("goal_not_reached", "no")
    return ResultRecord(instance_id="t1_00", task="gridworld", tier=1, split="test", method="csp", model="gpt4o",
                        is_oracle=False, strict=verdict, paper=verdict, success_strict=ok, success_paper=ok)


def last_line(width: int) -> str:
    out = io.StringIO()
    console = Console(file=out, width=width, force_terminal=False, color_system=None)
    with RunProgress(total=140, label=LABEL, console=console) as bar:
        bar.advance(record(True), 12.3456)
        bar.advance(record(False), 12.3456)
    return out.getvalue().splitlines()[-1]


@pytest.mark.parametrize("width", [80, 100])
def test_counts_and_times_stay_whole_on_a_narrow_terminal(width: int) -> None:
    line = last_line(width)
    assert len(line) <= width
    assert "2/140" in line and "solved 1 failed 1" in line and "$12.3456" in line
    assert re.search(r" \d:\d\d:\d\d (\d:\d\d:\d\d|-:--:--)$", line.rstrip()), line  # elapsed, then remaining


def test_a_wide_terminal_shows_the_whole_label_as_text() -> None:
    line = last_line(160)
    assert LABEL in line  # not read as rich markup, nor cut
