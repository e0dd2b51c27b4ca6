"""The report's numbers against counts made by hand from the fixture runs."""

from __future__ import annotations

import csv
import os
from pathlib import Path

import pytest
from report_fixtures import BW_CSP, BW_ORACLE, GRID_CODE, GRID_CSP, Inst, make_runs, markdown_table, write_run

from csp.cli.report import main
from csp.report.build import write_report


def pct(insts: list[Inst], attr: str) -> str:
    solved = sum(getattr(i, attr) for i in insts)
    return f"{100 * solved / len(insts):.1f} ({solved}/{len(insts)})"


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One report over the fixture runs, shared by the read-only tests below."""
    root = tmp_path_factory.mktemp("report")
    write_report([make_runs(root / "runs")], root / "out", draw_plans=False)
    return root / "out"


@pytest.fixture
def report_text(built: Path) -> str:
    return (built / "report.md").read_text()


def test_table_one_strict_and_paper_match_hand_counts(report_text: str) -> None:
    strict = {r["task"]: r for r in markdown_table(report_text, "Table I, strict scoring: success % of gpt4o")}
    assert strict["gridworld"]["csp"] == "50.0 (2/4)" == pct(GRID_CSP, "strict")
    assert strict["gridworld"]["code_answer"] == "33.3 (1/3)" == pct(GRID_CODE, "strict")
    # The oracle's blocksworld run (1/2) must not be pooled with gpt4o's (2/2).
    assert strict["blocksworld"]["csp"] == "100.0 (2/2)" == pct(BW_CSP, "strict")
    assert strict["blocksworld"]["code_answer"] == "-"
    assert strict["average"]["csp"] == "75.0 (2 tasks)"
    assert strict["average"]["code_answer"] == "33.3 (1 tasks)"
    paper = {r["task"]: r for r in markdown_table(report_text, "Table I, paper scoring: success % of gpt4o")}
    assert paper["gridworld"]["csp"] == "75.0 (3/4)" == pct(GRID_CSP, "paper")
    assert paper["gridworld"]["code_answer"] == "66.7 (2/3)" == pct(GRID_CODE, "paper")
    assert list(strict["gridworld"])[1:] == ["csp", "code_answer"]  # the paper's column order


def test_details_ratio_tokens_cost_per_solved(report_text: str) -> None:
    rows = {(r["task"], r["method"]): r for r in markdown_table(report_text, "Optimality, tokens and cost: gpt4o")}
    grid = rows[("gridworld", "csp")]
    solved = [i for i in GRID_CSP if i.strict]
    tokens = sum(i.tokens_in + i.tokens_out for i in GRID_CSP)
    cost = sum(i.cost for i in GRID_CSP)
    assert grid["mean ratio (n)"] == f"{sum(i.ratio for i in solved) / len(solved):.3f} ({len(solved)})" == "1.250 (2)"
    assert grid["tokens / solved"] == f"{tokens / len(solved):.0f}" == "405"
    assert grid["cost / solved ($)"] == f"{cost / len(solved):.4f}" == "0.0350"
    # t2_01's error was written before faults had a class: a failed, evaluated instance, as it always counted.
    assert (grid["evaluated"], grid["faults"], grid["truncated"], grid["not evaluated"]) == \
        ("4", "1 (unclassified 1)", "0", "0")
    assert rows[("blocksworld", "csp")]["mean ratio (n)"] == "1.500 (2)"
    assert rows[("gridworld", "code_answer")]["tokens / solved"] == "100"


def test_oracle_runs_are_apart_and_marked(report_text: str) -> None:
    llm_part, oracle_part = report_text.split("## Oracle runs (reference solver, not LLM results)")
    assert "oracle" not in markdown_table(llm_part, "Table I, strict scoring: success % of gpt4o")[0]
    title = "Table I, strict scoring: success % of oracle (oracle: reference solver, not an LLM)"
    rows = {r["task"]: r for r in markdown_table(oracle_part, title)}
    assert rows["blocksworld"]["csp"] == "50.0 (1/2)" == pct(BW_ORACLE, "strict")
    models = {r["model"]: r for r in markdown_table(llm_part, "Average success % per model, strict scoring")}
    assert set(models) == {"gpt4o"}


def test_csv_per_run_and_per_instance(built: Path) -> None:
    runs = {r["run"]: r for r in csv.DictReader(open(built / "runs.csv"))}
    assert set(runs) == {"A", "B", "C", "D"}
    assert (runs["A"]["n"], runs["A"]["solved_strict"], runs["A"]["solved_paper"]) == ("4", "2", "3")
    assert float(runs["A"]["mean_ratio"]) == pytest.approx(1.25)
    assert float(runs["A"]["cost_per_solved"]) == pytest.approx(0.035)
    assert runs["D"]["is_oracle"] == "True" and runs["A"]["is_oracle"] == "False"
    assert runs["A"]["max_rounds"] == "3"
    instances = list(csv.DictReader(open(built / "instances.csv")))
    assert len(instances) == len(GRID_CSP) + len(GRID_CODE) + len(BW_CSP) + len(BW_ORACLE)
    row = next(r for r in instances if r["run"] == "A" and r["instance_id"] == "t1_01")
    assert (row["success_strict"], row["success_paper"], row["strict_code"]) == ("False", "True", "goal_not_reached")


def test_rounds_sweep_gets_one_column_per_max_rounds(tmp_path: Path) -> None:
    one = [Inst("t1_00", 1, False, False), Inst("t1_01", 1, True, True, 1.0)]
    three = [Inst("t1_00", 1, True, True, 1.0), Inst("t1_01", 1, True, True, 1.0)]
    write_run(tmp_path / "m" / "0", task="gridworld", method="csp", model="gpt4o", insts=one, max_rounds=1)
    write_run(tmp_path / "m" / "1", task="gridworld", method="csp", model="gpt4o", insts=three, max_rounds=3)
    write_report([tmp_path / "m"], tmp_path / "out", draw_plans=False)
    text = (tmp_path / "out" / "report.md").read_text()
    row = markdown_table(text, "Table I, strict scoring: success % of gpt4o")[0]
    assert row["csp[max_rounds=1]"] == "50.0 (1/2)"
    assert row["csp"] == "100.0 (2/2)"  # 3 rounds is csp's own setting
    assert (tmp_path / "out" / "plots" / "success_by_rounds_gpt4o.png").is_file()


def test_output_defaults_to_the_single_path(runs_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main([str(runs_dir / "A"), "--no-plans"]) == 0
    assert (runs_dir / "A" / "report.md").is_file() and (runs_dir / "A" / "report.html").is_file()
    assert str(runs_dir / "A" / "report.md") in capsys.readouterr().out


@pytest.mark.parametrize("make", ["missing", "empty"])
def test_bad_inputs_end_in_one_line(tmp_path: Path, make: str, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "nothing"
    if make == "empty":
        path.mkdir()
    assert main([str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1


def test_an_instance_in_two_runs_counts_once_the_latest_finished(tmp_path: Path) -> None:
    x = write_run(tmp_path / "m" / "x", task="gridworld", method="csp", model="gpt4o",
                  insts=[Inst("t1_00", 1, True, True)])
    y = write_run(tmp_path / "m" / "y", task="gridworld", method="csp", model="gpt4o",
                  insts=[Inst("t1_00", 1, False, False), Inst("t1_01", 1, False, False)])
    # Older results carry no finish time: the results file's modification time decides; x finished last.
    os.utime(y / "results.jsonl", (1_000_000, 1_000_000))
    os.utime(x / "results.jsonl", (2_000_000, 2_000_000))
    write_report([tmp_path / "m"], tmp_path / "out", draw_plans=False)
    text = (tmp_path / "out" / "report.md").read_text()
    assert markdown_table(text, "Table I, strict scoring: success % of gpt4o")[0]["csp"] == "50.0 (1/2)"
    assert "1 results repeat an instance" in text and "the result finished last is counted" in text
    rows = {(r["run"], r["instance_id"]): r["counted"] for r in csv.DictReader(open(tmp_path / "out" / "instances.csv"))}
    assert rows == {("x", "t1_00"): "True", ("y", "t1_00"): "False", ("y", "t1_01"): "True"}
