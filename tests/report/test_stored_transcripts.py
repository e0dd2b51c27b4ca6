"""Transcripts written before the trace was typed still load: every step into its own record, stored again as it was.

tests/report/data/old_transcripts.jsonl holds one transcript per method (and a closed-loop BoxNet3D one), as
runs wrote them to transcripts/<id>.json, with long texts clipped and at most two LM calls kept.
"""

import json
from pathlib import Path

import pytest
from report_fixtures import Inst, write_run

from csp.methods.result import ProgramStep, Step
from csp.report.load import load_runs
from csp.report.steps import rounds_html
from csp.run.transcript import InstanceTranscript

STORED = [json.loads(line) for line in (Path(__file__).parent / "data" / "old_transcripts.jsonl").read_text().splitlines()]


@pytest.mark.parametrize("stored", STORED, ids=lambda d: f"{d['task']}-{d['method']}")
def test_a_stored_transcript_loads_typed_and_keeps_every_value(stored):
    transcript = InstanceTranscript.model_validate(stored)
    assert len(transcript.trace) == len(stored["trace"]) > 0
    assert all(isinstance(step, Step) and type(step) is not Step for step in transcript.trace)
    dumped = transcript.model_dump(mode="json")
    # Fields added since (the fault that ended the method) come back unset, every stored one as it was.
    assert set(dumped) - set(stored) == {"fault"} and dumped["fault"] is None
    assert set(stored) <= set(dumped)
    for old, new in zip(stored["trace"], dumped["trace"], strict=True):
        assert (new["kind"], new["round"]) == (old["kind"], old.get("round", 0))
        assert {k: new["data"][k] for k in old["data"]} == old["data"]
        assert all(v is None for k, v in new["data"].items() if k not in old["data"])  # only unset fields are added


def test_the_closed_loop_keeps_which_plan_call_each_step_belongs_to():
    stored = next(d for d in STORED if d["task"] == "boxnet3d")
    trace = InstanceTranscript.model_validate(stored).trace
    assert [step.plan_call for step in trace] == [step["data"]["plan_call"] for step in stored["trace"]]


def test_sandbox_time_and_answer_rounds_read_from_a_stored_csp_trace():
    stored = next(d for d in STORED if d["method"] == "csp" and d["task"] == "gridworld")
    trace = InstanceTranscript.model_validate(stored).trace
    walls = [s["data"]["execution"]["wall_s"] for s in stored["trace"] if (s["data"].get("execution") or {})]
    assert trace.sandbox_seconds() == pytest.approx(sum(walls)) and walls
    assert all(isinstance(step, ProgramStep) for step in trace.answer_rounds()) and trace.answer_rounds()


def test_the_report_reads_a_stored_transcript_from_its_run_folder(tmp_path):
    stored = next(d for d in STORED if d["method"] == "csp" and d["task"] == "gridworld")
    write_run(tmp_path / "runs" / "A", task="gridworld", method="csp", model="oracle", is_oracle=True,
              insts=[Inst(stored["instance_id"], 1, True, True, 1.0)], transcripts={stored["instance_id"]: stored})
    (run,) = load_runs([tmp_path / "runs"])
    transcript = run.transcript(stored["instance_id"])
    assert transcript is not None and transcript.prompt == stored["prompt"]
    html = rounds_html(transcript.trace)
    assert "<h4>TaskLLM: program</h4>" in html and "<h4>SteerLLM: decision" in html
    assert run.transcript("t9_99") is None  # no transcript: the page says so
