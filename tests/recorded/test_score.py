"""`python -m csp score`: answers of any harness judged into run folders, bad lines named, nothing judged twice."""

from __future__ import annotations

import json

from csp.cli.score import main as score
from csp.run.results import RESULTS_FILE, ResultsFile

PLAN_1 = "<<<\n(unstack a b)\n(put-down a)\n(pick-up b)\n(stack b c)\n>>>"


def _lines(path, items):
    path.write_text("\n".join(x if isinstance(x, str) else json.dumps(x) for x in items) + "\n")
    return path


def test_answers_are_judged_per_model_and_bad_lines_named(imported, tmp_path, capsys):
    answers = _lines(tmp_path / "theirs.jsonl", [
        {"instance": "instance-1", "answer": PLAN_1, "model": "their-model", "label": True},
        "not json",
        {"instance_id": "instance-2.pddl", "answer": "<<<(stack a b)>>>", "model": "their-model", "label": False},
        {"id": "instance-7", "answer": "x"},
        {"instance": "instance-2", "answer": "<<<(pick-up a)\n(stack a b)>>>"},
        {"answer": "no instance named"},
    ])
    out = tmp_path / "scored"
    assert score(["+task=planbench_bw", f"answers={answers}", f"out={out}"]) == 2
    err = capsys.readouterr().err.splitlines()
    bad = [line for line in err if line.startswith("warning:")]
    assert [line.split(": line ")[1].split(":")[0] for line in bad] == ["2", "4", "6"]
    assert "no instance 'instance-7'" in bad[1] and "instance: Field required" in bad[2]
    theirs = ResultsFile(out / "their-model" / RESULTS_FILE).read()
    assert sorted((r.source, r.success_strict, r.recorded.external_label, r.recorded.line) for r in theirs) == [
        ("instance-1.pddl", True, True, 1), ("instance-2.pddl", False, False, 3)]
    assert all(r.method_label == "recorded[answers:theirs]" and r.cost_usd == 0 and not r.is_oracle for r in theirs)
    [unnamed] = ResultsFile(out / "unnamed" / RESULTS_FILE).read()
    assert unnamed.success_strict and unnamed.recorded.external_label is None
    assert (out / "their-model" / "summary.md").is_file()


def test_scoring_again_judges_nothing_twice(imported, tmp_path, capsys):
    answers = _lines(tmp_path / "a.jsonl", [{"instance": "instance-1", "answer": PLAN_1, "model": "m"}])
    args = ["+task=planbench_bw", f"answers={answers}", f"out={tmp_path / 'o'}"]
    assert score(args) == 0
    _lines(answers, [{"instance": "instance-1", "answer": PLAN_1, "model": "m"},
                     {"instance": "instance-2", "answer": "<<<(stack a b)>>>", "model": "m"}])
    assert score(args) == 0
    assert "2 lines, 1 judged, 1 already judged" in capsys.readouterr().err
    assert len((tmp_path / "o" / "m" / RESULTS_FILE).read_text().splitlines()) == 2


def test_bad_command_lines_are_one_line_and_exit_2(imported, tmp_path, capsys):
    for argv, expected in ([["answers=x.jsonl"], "missing task="],
                           [["+task=planbench_bw", "answers=nope.jsonl"], "answers file not found"],
                           [["+task=nope", f"answers={_lines(tmp_path / 'a.jsonl', ['{}'])}"], "nope"],
                           [["+task=planbench_bw", "answers=a", "colour=red"], "unexpected argument 'colour=red'"]):
        assert score(argv) == 2
        err = capsys.readouterr().err.strip()
        assert expected in err and "\n" not in err and "Traceback" not in err


def test_reports_keep_recorded_answers_apart_from_runs_made_here(imported, tmp_path):
    from csp.report.aggregate import entries
    from csp.report.load import load_runs

    answers = _lines(tmp_path / "a.jsonl", [{"instance": "instance-1", "answer": PLAN_1, "model": "gpt4o"}])
    assert score(["+task=planbench_bw", f"answers={answers}", f"out={tmp_path / 'o'}"]) == 0
    [entry] = entries(load_runs([tmp_path / "o"]))
    assert entry.model.startswith("gpt4o") and entry.model.endswith(" · recorded by answers") and not entry.is_oracle
