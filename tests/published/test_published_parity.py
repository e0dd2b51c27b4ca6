"""Paper scoring against the published checkers' rules on imported fixture instances; strict stays strict."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from csp.published.importer import import_published
from csp.tasks import store
from csp.tasks.base import Scoring, get_task

FIXTURES = Path(__file__).parent / "fixtures"
ANSWERS = yaml.safe_load((FIXTURES / "answers.yaml").read_text())
CASES = [(task, case) for task, cases in ANSWERS.items() for case in cases]


@pytest.fixture(scope="module")
def imported(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("published")
    import_published(FIXTURES / "dataset_gather", out_root=out, budget_s=5.0)
    return out


def instance(out: Path, task: str, iid: str):
    return store.read_instance(get_task(task), out / task / "published" / f"{iid}.yaml")


@pytest.mark.parametrize(("task", "case"), CASES, ids=[f"{t}:{c['instance']}:{c['why'][:40]}" for t, c in CASES])
def test_paper_scoring_follows_the_published_rules(imported, task, case):
    inst = instance(imported, task, case["instance"])
    paper = get_task(task).check(inst, case["answer"], Scoring.PAPER)
    strict = get_task(task).check(inst, case["answer"], Scoring.STRICT)
    expected_paper = case.get("paper", case["published"])
    assert paper.valid is expected_paper, f"{case['why']}: paper verdict {paper.code}: {paper.message}"
    assert strict.valid is case["strict"], f"{case['why']}: strict verdict {strict.code}: {strict.message}"


def test_every_published_leniency_is_rejected_by_strict():
    lenient = [c for _, c in CASES if c["published"] and not c["strict"]]
    assert len(lenient) >= 10
    # Strict only ever accepts what the published rules accept too, bar answers only our strict parser reads.
    assert not [c for _, c in CASES if c["strict"] and not c["published"] and "format_tolerance" not in c]


def test_divergences_are_few_and_explained():
    divergent = [c for _, c in CASES if "paper" in c]
    assert all(c["paper"] != c["published"] and c.get("divergence") for c in divergent)
    assert {t for t, c in CASES if "paper" in c} == {"boxlift"}


def test_each_task_has_accepted_and_rejected_fixture_answers():
    for task, cases in ANSWERS.items():
        assert {c["published"] for c in cases} == {True, False}, task


def test_reference_answers_of_imported_instances_pass_both_scorings(imported):
    for task in ANSWERS:
        for path in sorted((imported / task / "published").glob("*.yaml")):
            inst = store.read_instance(get_task(task), path)
            for scoring in Scoring:
                verdict = get_task(task).check(inst, inst.reference.answer, scoring)
                assert verdict.valid and verdict.metrics["cost"] == inst.reference.cost, (path.name, scoring)
