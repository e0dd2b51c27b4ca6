"""import-planbench on a folder the tests write: families with the files' names, recorded runs in the schema of any
run, both readings judged, agreement with VAL's labels explained, logs whose plan is not VAL's set apart."""

from __future__ import annotations

from csp.recorded.agreement import agreements, recorded_folders
from csp.run.results import RESULTS_FILE, ResultsFile
from csp.tasks.store import find_instance, load_instances


def _run(runs, model, prompt):
    return ResultsFile(runs / "bw" / model / prompt / RESULTS_FILE).read()


def _agreement(runs, model):
    return next(t for t in agreements(recorded_folders(runs)) if t.model == model)


def test_a_set_becomes_a_family_whose_instances_keep_their_file_names(imported):
    _root, _runs, out, code, _base = imported
    assert code == 0
    assert "planbench_bw: imported 2 problems" in out
    assert sorted(i.source for i in load_instances("planbench_bw")) == ["instance-1.pddl", "instance-2.pddl"]
    assert find_instance("planbench_bw", "instance-1").reference.cost == 4


def test_a_set_csp_cannot_read_is_refused_in_one_line_naming_why(imported):
    out = imported[2]
    [line] = [x for x in out.splitlines() if x.startswith("derived:")]
    assert "refused" in line and "needs :derived-predicates" in line


def test_each_result_file_is_a_recorded_run_labelled_and_free(imported):
    runs = imported[1]
    records = _run(runs, "model-x", "task_1_plan_generation")
    assert len(records) == 2
    for r in records:
        assert r.method_label == "recorded[planbench:task_1_plan_generation]" and r.model == "model-x"
        assert not r.is_oracle and r.roles["task"].name == "model-x"
        assert r.lm_calls == r.tokens_in == r.tokens_out == 0 and r.cost_usd == 0.0
        assert r.recorded is not None and r.recorded.source == "planbench" and r.recorded.external_label is True
        assert {v.reading for v in r.recorded.readings} == {"extracted", "raw"}
        assert r.source in {"instance-1.pddl", "instance-2.pddl"}


def test_natural_language_answers_are_read_through_the_configs_words(imported):
    by_source = {r.source: r for r in _run(imported[1], "model-x", "task_1_plan_generation")}
    first = by_source["instance-1.pddl"].recorded
    assert first.reading("raw").verdict.valid and first.reading("raw").steps == 4  # one sentence per action
    assert first.reading("extracted").verdict.valid
    second = by_source["instance-2.pddl"].recorded
    assert second.reading("raw").verdict.code == "malformed"
    assert "names 2 objects where 'pick up' takes 1" in second.reading("raw").verdict.message
    assert second.reading("extracted").verdict.valid


def test_both_spellings_of_a_result_file_read_alike(imported):
    records = {r.source: r for r in _run(imported[1], "model-y", "task_1_plan_generation_pddl")}
    assert len(records) == 2  # instance 9 is not in the set; the record without an answer is skipped
    first = records["instance-1.pddl"]
    assert first.recorded.external_label is True and first.success_strict and first.success_paper
    assert records["instance-2.pddl"].recorded.external_label is True  # the string "True"


def test_agreement_counts_and_explains_every_disagreement(imported):
    x = _agreement(imported[1], "model-x")
    assert (x.answers, x.external_accepts, x.judged["extracted"], x.agree["extracted"]) == (2, 2, 2, 2)
    assert x.agree["raw"] == 1 and x.legality == 0
    [d] = x.disagreements
    assert (d.reading, d.csp, d.external, d.kind, d.source) == ("raw", "malformed", True, "format", "instance-2.pddl")
    assert "does not guess" in d.cause
    y = _agreement(imported[1], "model-y")
    assert y.legality == 1  # the label that is wrong on purpose
    [bad] = [d for d in y.disagreements if d.reading == "extracted"]
    assert bad.csp == "precondition_unsatisfied" and bad.independent is False  # unified-planning's validator agrees
    assert "label does not fit the stored plan" in bad.cause and y.legality_confirmed == 1


def test_logs_whose_plan_is_not_what_val_judged_are_set_apart(imported):
    by_name = _agreement(imported[1], "model-z")
    assert not by_name.comparable and "backprompt" in by_name.why_not
    by_content = _agreement(imported[1], "model-w")
    assert not by_content.comparable and "not the one VAL judged" in by_content.why_not
    assert "NOT COMPARED" in next(x for x in imported[2].splitlines() if "model-w" in x)


def test_importing_again_keeps_what_is_recorded(imported, capsys):
    from csp.cli import tasks as cli

    root, runs, _out, _code, _base = imported
    before = (runs / "bw" / "model-x" / "task_1_plan_generation" / RESULTS_FILE).read_text()
    assert cli.main(["import-planbench", str(root), "--sets", "bw", "--runs", str(runs), "--reuse"]) == 0
    assert "kept from an earlier import" in capsys.readouterr().out
    assert (runs / "bw" / "model-x" / "task_1_plan_generation" / RESULTS_FILE).read_text() == before


def test_an_unknown_set_is_refused_in_one_line(imported, capsys):
    from csp.cli import tasks as cli

    assert cli.main(["import-planbench", str(imported[0]), "--sets", "nope", "--runs", str(imported[1])]) == 2
    err = capsys.readouterr().err.strip()
    assert "no set 'nope'" in err and "\n" not in err


def test_the_report_puts_planbench_figure_beside_csp_and_plots_plan_length(imported):
    from csp.recorded.report import write_report

    _root, runs, _out, _code, base = imported
    path = write_report(runs, [], base / "report")
    text = path.read_text()
    assert "| model-x | task_1_plan_generation | 2 | 100.0% (2/2) | 100.0% (2/2) | 50.0% (1/2) |" in text
    assert "Valmeekam" in text and "| instance-2.pddl | raw | malformed" in text
    assert (base / "report" / "plan_length_planbench_bw.png").stat().st_size > 1000


def test_files_without_answers_and_answers_without_problems_are_said_so(imported):
    out = imported[2]
    assert "model-v/task_1_plan_generation.json: 1 records, none storing a response or an extracted plan" in out
    assert "task_1_plan_generation_pddl.json: 1 answers to instances the set's problems lack (9), left out" in out


def test_planbench_ground_truths_are_judged_and_set_against_csp_bounds(imported):
    assert ("bw: PlanBench's ground-truth plans: 2 of 2 valid by csp, 0 shorter than csp's lower bound, "
            "0 longer than csp's reference") in imported[2]  # a plan file's comment line is not an action
