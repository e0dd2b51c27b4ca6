"""variant=mystery through the runner and the report: recorded, judged by the plain rules, shown beside plain."""

import json

import pytest

from csp.report.build import write_report
from csp.run.compose import compose_settings
from csp.run.evaluation import Evaluation


def run(out, *overrides):
    settings = compose_settings("+task=blocksworld", "method=code_answer", "n=1", "runner.progress=false", *overrides)
    return Evaluation(settings, out, echo=lambda _: None).run()


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("variant_runs")
    return base, run(base / "plain"), run(base / "mystery", "variant=mystery")


def test_results_and_transcripts_record_the_variant(runs):
    base, plain, mystery = runs
    assert [r.variant for r in plain] == ["plain"] and [r.variant for r in mystery] == ["mystery"]
    assert mystery[0].success_strict and mystery[0].strict.metrics["cost"] == plain[0].strict.metrics["cost"]
    transcript = json.loads((base / "mystery" / "transcripts" / f"{mystery[0].instance_id}.json").read_text())
    assert transcript["variant"] == "mystery"
    assert "Move" not in transcript["answer"] and "block" not in transcript["prompt"].lower()


def test_a_mystery_run_does_not_resume_into_a_plain_folder(runs):
    base, _, _ = runs
    with pytest.raises(ValueError, match="variant"):
        run(base / "plain", "variant=mystery")


def test_report_shows_plain_and_mystery_side_by_side(runs, tmp_path):
    base, _, _ = runs
    write_report([base / "plain", base / "mystery"], tmp_path, draw_plans=False)
    text = (tmp_path / "report.md").read_text()
    assert "Plain and mystery prompts" in text
    assert "| blocksworld | code_answer | 100.0 (1/1) | 100.0 (1/1) | 0.0 |" in text
    assert "code_answer [mystery]" in text  # never pooled with the plain column
