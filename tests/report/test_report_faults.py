"""Fault classes in the report: an infrastructure fault is not a result (in no success rate nor its instance count,
shown as not evaluated by reason); a model fault is a failed result, shown by its reason, truncation counted apart."""

from __future__ import annotations

import csv
import os
from html import escape
from pathlib import Path

import pytest
from report_fixtures import TRANSCRIPT, Inst, markdown_table, write_run

from csp.faults import Fault
from csp.methods.result import Transcript
from csp.report.build import write_report
from csp.report.steps import step_html

ADDRESS = "http://gpu-box:8000/v1"


def fault(kind: str, reason: str, *, status: int | None = None) -> Fault:
    return Fault(kind=kind, reason=reason, message=f"{reason} at {ADDRESS}: check it", role="task", model="local",
                 api_base=ADDRESS, status=status)


TRUNCATED = Fault(kind="model", reason="truncated", role="task", model="local", api_base=ADDRESS,
                  message="the task model's reply was cut at the output limit of 512 tokens; raise model.max_tokens")
TIMEOUT = fault("infrastructure", "timeout")
# gridworld · csp · local: 1 solved, 1 plain failure, 2 model faults (one truncated), 3 infrastructure faults.
FAULTED = [
    Inst("t1_00", 1, True, True, 1.0, 10, 10, 0.01),
    Inst("t1_01", 1, False, False, fault=TRUNCATED),
    Inst("t2_00", 2, False, False, fault=fault("model", "unparseable")),
    Inst("t2_01", 2, False, False, fault=TIMEOUT),
    Inst("t3_00", 3, False, False, fault=TIMEOUT),
    Inst("t3_01", 3, False, False, fault=fault("infrastructure", "server_error", status=503)),
    Inst("t4_00", 4, False, False),
]
CALLS = [
    {"role": "task", "model": "local", "cost": 0.0, "finish_reason": "stop", "max_tokens": 512,
     "usage": {"prompt_tokens": 120, "completion_tokens": 40}},
    {"role": "task", "model": "local", "cost": 0.0, "finish_reason": "length", "max_tokens": 512,
     "usage": {"prompt_tokens": 130, "completion_tokens": 512}},
]


def truncated_transcript() -> dict:
    trace = [TRANSCRIPT["trace"][0], {"kind": "fault", "round": 0, "data": TRUNCATED.model_dump(mode="json")}]
    return {**TRANSCRIPT, "instance_id": "t1_01", "model": "local", "trace": trace, "calls": CALLS,
            "fault": TRUNCATED.model_dump(mode="json"), "error": TRUNCATED.message}


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("faults")
    write_run(root / "runs" / "F", task="gridworld", method="csp", model="local", insts=FAULTED,
              transcripts={"t1_01": truncated_transcript(), "t2_01": {
                  **TRANSCRIPT, "instance_id": "t2_01", "trace": [], "calls": [],
                  "fault": TIMEOUT.model_dump(mode="json")}})
    # Every blocksworld instance met an infrastructure fault: the cell has no result at all.
    write_run(root / "runs" / "G", task="blocksworld", method="csp", model="local",
              insts=[Inst("t1_00", 1, False, False, fault=TIMEOUT), Inst("t1_01", 1, False, False, fault=TIMEOUT)])
    write_report([root / "runs"], root / "out", draw_plans=False)
    return root / "out"


@pytest.fixture(scope="module")
def text(built: Path) -> str:
    return (built / "report.md").read_text()


def page(built: Path, instance_id: str) -> str:
    index = (built / "report.html").read_text()
    href = index.split(f'data-instance="F/{instance_id}" href="')[1].split('"')[0]
    return (built / href).read_text()


def test_infrastructure_faults_are_out_of_the_success_rate_and_model_faults_in_it(text: str) -> None:
    strict = {r["task"]: r for r in markdown_table(text, "Table I, strict scoring: success % of local")}
    # Evaluated: t1_00 (solved), t1_01 (truncated), t2_00 (unparseable), t4_00 (failed); 3 not evaluated.
    assert strict["gridworld"]["csp"] == "25.0 (1/4; 3 not evaluated)"
    assert strict["blocksworld"]["csp"] == "- (2 not evaluated)"
    assert strict["average"]["csp"] == "25.0 (1 tasks)"  # the cell without results does not pull it to 0
    models = markdown_table(text, "Average success % per model, strict scoring")
    assert models == [{"model": "local", "csp": "25.0 (1 tasks)"}]


def test_details_table_has_faults_truncated_and_not_evaluated_columns(text: str) -> None:
    rows = {r["task"]: r for r in markdown_table(text, "Optimality, tokens and cost: local")}
    grid = rows["gridworld"]
    assert (grid["evaluated"], grid["strict %"], grid["paper %"]) == ("4", "25.0", "25.0")
    assert grid["faults"] == "2 (truncated 1, unparseable 1)"
    assert grid["truncated"] == "1"
    assert grid["not evaluated"] == "3 (timeout 2, server_error 1)"
    blocks = rows["blocksworld"]
    assert (blocks["evaluated"], blocks["strict %"], blocks["faults"], blocks["not evaluated"]) == \
        ("0", "-", "0", "2 (timeout 2)")
    assert "Not evaluated: 5 (timeout 4, server_error 1)." in text
    assert "Model faults: 2 (truncated 1, unparseable 1)." in text
    assert "`F`: " in text and "7 results (3 not evaluated)" in text


def test_csv_rows_carry_the_fault_class(built: Path) -> None:
    rows = {(r["run"], r["instance_id"]): r for r in csv.DictReader(open(built / "instances.csv"))}
    cols = ("evaluated", "fault_kind", "fault_reason", "error")
    assert tuple(rows[("F", "t1_00")][c] for c in cols) == ("True", "", "", "")
    assert tuple(rows[("F", "t1_01")][c] for c in cols) == ("True", "model", "truncated", TRUNCATED.message)
    assert tuple(rows[("F", "t2_01")][c] for c in cols) == ("False", "infrastructure", "timeout", TIMEOUT.message)
    assert tuple(rows[("F", "t3_01")][c] for c in cols)[:3] == ("False", "infrastructure", "server_error")
    runs = {r["run"]: r for r in csv.DictReader(open(built / "runs.csv"))}
    f = runs["F"]
    assert (f["n"], f["solved_strict"], f["pct_strict"]) == ("4", "1", "25.0")
    assert (f["model_faults"], f["model_fault_reasons"], f["truncated"]) == ("2", "truncated 1; unparseable 1", "1")
    assert (f["not_evaluated"], f["not_evaluated_reasons"]) == ("3", "timeout 2; server_error 1")
    assert "lm_errors" not in f


def test_old_error_without_a_class_is_unclassified_in_the_csv(tmp_path: Path) -> None:
    write_run(tmp_path / "runs" / "O", task="gridworld", method="csp", model="gpt4o",
              insts=[Inst("t1_00", 1, False, False, error="RateLimitError: too many requests")])
    write_report([tmp_path / "runs"], tmp_path / "out", draw_plans=False)
    (row,) = csv.DictReader(open(tmp_path / "out" / "instances.csv"))
    assert (row["evaluated"], row["fault_kind"], row["fault_reason"]) == ("True", "", "unclassified")


def test_index_marks_each_instance_fault(built: Path) -> None:
    index = (built / "report.html").read_text()
    row = index.split('data-instance="F/t2_01"')[1].split("</tr>")[0]
    assert '<td class="fault">not evaluated: timeout</td>' in row
    row = index.split('data-instance="F/t1_01"')[1].split("</tr>")[0]
    assert '<td class="fault">model: truncated</td>' in row
    row = index.split('data-instance="F/t1_00"')[1].split("</tr>")[0]
    assert '<td class="fault"></td>' in row


def test_instance_page_shows_the_fault_and_each_call_finish_reason(built: Path) -> None:
    html = page(built, "t1_01")
    assert '<td class="fault-class">model fault: truncated</td>' in html
    section = html.split('<section id="fault">')[1].split("</section>")[0]
    assert "model fault (the instance is evaluated and failed)" in section
    assert '<td class="fault-reason">truncated</td>' in section
    assert f'<td class="fault-message">{escape(TRUNCATED.message)}</td>' in section
    assert '<td class="fault-role">task</td>' in section and f'<td class="fault-address">{ADDRESS}</td>' in section
    calls = html.split('<table class="calls">')[1].split("</table>")[0]
    assert calls.count("<tr") == 3  # the header and two calls
    assert '<td class="finish-reason">stop</td>' in calls
    assert '<tr class="truncated"><td>2</td>' in calls
    assert '<td class="finish-reason">length (cut at the output limit)</td>' in calls and "130/512" in calls
    # The trace ends with the fault step.
    assert html.rindex("<h4>Fault (model): truncated</h4>") > html.index("<h4>TaskLLM: program</h4>")


def test_instance_page_of_an_infrastructure_fault_says_not_evaluated(built: Path) -> None:
    html = page(built, "t3_01")
    assert '<td class="fault-class">infrastructure fault: server_error</td>' in html
    assert "not evaluated: not a result; a resumed run tries it again" in html
    assert '<td class="fault-HTTP-status">503</td>' in html and f'<td class="fault-address">{ADDRESS}</td>' in html


def test_the_fault_step_is_laid_out() -> None:
    stored = {"kind": "fault", "round": 1, "data": {**TIMEOUT.model_dump(mode="json"), "detail": "ReadTimeout: x"}}
    html = step_html(Transcript.model_validate([stored])[0])
    assert html.startswith("<h4>Fault (infrastructure): timeout</h4>")
    assert f'<td class="fault-message">{TIMEOUT.message}</td>' in html
    assert '<pre class="fault-detail">ReadTimeout: x</pre>' in html
    assert "not recorded" in step_html(Transcript.model_validate([{"kind": "fault", "data": {}}])[0])


def test_a_later_infrastructure_fault_never_replaces_an_evaluated_result(tmp_path: Path) -> None:
    x = write_run(tmp_path / "m" / "x", task="gridworld", method="csp", model="gpt4o",
                  insts=[Inst("t1_00", 1, True, True, 1.0)])
    y = write_run(tmp_path / "m" / "y", task="gridworld", method="csp", model="gpt4o",
                  insts=[Inst("t1_00", 1, False, False, fault=TIMEOUT), Inst("t1_01", 1, False, False)])
    os.utime(x / "results.jsonl", (1_000_000, 1_000_000))
    os.utime(y / "results.jsonl", (2_000_000, 2_000_000))  # y's fault finished last
    write_report([tmp_path / "m"], tmp_path / "out", draw_plans=False)
    text = (tmp_path / "out" / "report.md").read_text()
    assert markdown_table(text, "Table I, strict scoring: success % of gpt4o")[0]["csp"] == "50.0 (1/2)"
    instances = csv.DictReader(open(tmp_path / "out" / "instances.csv"))
    rows = {(r["run"], r["instance_id"]): r["counted"] for r in instances}
    assert rows == {("x", "t1_00"): "True", ("y", "t1_00"): "False", ("y", "t1_01"): "True"}
