"""Unreadable results lines (a cut last line, garbage) are named by line number, by the run and the report,
and left in the file: nothing recorded is lost, and their instances run again."""

from __future__ import annotations

import logging
from pathlib import Path

import pytest
from runner_support import settings_for

from csp.report.load import load_runs
from csp.run.evaluation import Evaluation
from csp.run.results import ResultsFile

SETTINGS = ("+task=gridworld", "model=oracle", "method.max_rounds=1", "runner.progress=false")


@pytest.fixture(scope="module")
def damaged(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A run of two instances, then a garbage line and the first half of a third instance's line."""
    folder = tmp_path_factory.mktemp("damaged")
    Evaluation(settings_for(*SETTINGS, "n=2"), folder, echo=lambda _: None).run()
    lines = (folder / "results.jsonl").read_text().splitlines()
    cut = lines[1].replace('"t1_01"', '"t1_02"')[: len(lines[1]) // 2]
    (folder / "results.jsonl").write_text("\n".join([*lines, "not a result", cut]))
    return folder


def test_the_file_names_the_unreadable_line_numbers(damaged: Path) -> None:
    results = ResultsFile(damaged / "results.jsonl")
    assert len(results.read()) == 2 and results.unreadable == [3, 4]
    warning = results.unreadable_warning()
    assert warning is not None and "2 lines (3, 4)" in warning and "\n" not in warning


def test_the_run_warns_and_keeps_every_line(damaged: Path, tmp_path: Path) -> None:
    folder = tmp_path / "run"
    folder.mkdir()
    for name in ("results.jsonl", "run.json"):
        (folder / name).write_bytes((damaged / name).read_bytes())
    before = (folder / "results.jsonl").read_text()
    said: list[str] = []
    records = Evaluation(settings_for(*SETTINGS, "n=3"), folder, echo=said.append).run()
    assert said[0].startswith("warning: ") and "unreadable 2 lines (3, 4)" in said[0]
    assert sorted(r.instance_id for r in records) == ["t1_00", "t1_01", "t1_02"]  # t1_02 ran again
    after = (folder / "results.jsonl").read_text()
    assert after.startswith(before)  # the damaged lines stay where they were


def test_the_report_warns_with_the_line_numbers(damaged: Path, caplog: pytest.LogCaptureFixture) -> None:
    with caplog.at_level(logging.WARNING, logger="csp.report.load"):
        [run] = load_runs([damaged])
    assert len(run.records) == 2
    assert [r.getMessage() for r in caplog.records if "unreadable 2 lines (3, 4)" in r.getMessage()]
