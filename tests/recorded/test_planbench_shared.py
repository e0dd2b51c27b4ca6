"""PlanBench's own problems and recorded answers (`../shared/planbench` beside the checkout, when present): on three
problems of each set, every result file is read and judged, and csp agrees with VAL on every extracted plan
except where unified-planning's validator shows the label is not the stored plan's."""

from __future__ import annotations

from pathlib import Path

import pytest

SHARED = Path(__file__).resolve().parents[2].parent / "shared" / "planbench"
pytestmark = pytest.mark.skipif(not (SHARED / "configs").is_dir(), reason="../shared/planbench is not present")
PER_SET = 3


@pytest.fixture(scope="module")
def judged(tmp_path_factory):
    from csp.recorded.agreement import agreements
    from csp.recorded.planbench import find_sets, read_result_file, result_files
    from csp.recorded.planbench_import import _by_source, family_name, write_run
    from csp.tasks.pddl.family import PddlInstance
    from csp.tasks.pddl.importer import write_family

    base = tmp_path_factory.mktemp("shared")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("CSP_TASKS_DIR", str(base / "tasks"))
        mp.setenv("CSP_CONF_DIR", str(base / "conf"))
        runs = []
        sets = find_sets(SHARED)
        for found in sets:
            # no references are needed to judge answers: the family is written without solving its problems
            instances = [PddlInstance(task=family_name(found.config.name), id=f"t1_{k:02d}", tier=1, seed=0,
                                      problem=p.read_text(), objects=0, source=p.name)
                         for k, p in enumerate(sorted(found.problems.glob("*.pddl"))[:PER_SET])]
            write_family(family_name(found.config.name), found.domain.read_text(), instances, 2.0, [1])
            _by_source.cache_clear()
            runs += [write_run(found, read_result_file(p, found.config.name), SHARED, base / "runs")
                     for p in result_files(SHARED, found.config.name)]
        yield sets, runs, agreements(r.folder for r in runs if r.written)


def test_every_set_and_result_file_is_read(judged):
    sets, runs, tables = judged
    assert {s.config.name for s in sets} >= {"blocksworld", "mystery_blocksworld", "logistics"}
    assert len(runs) >= 40 and sum(r.answers for r in runs) >= 5000
    assert sum(t.answers for t in tables) >= 120  # three problems a set, answered in most files


def test_csp_and_val_agree_on_legality_save_labels_unified_planning_refutes(judged):
    tables = judged[2]
    for t in tables:
        assert t.agree.get("extracted", 0) + len([d for d in t.disagreements if d.reading == "extracted"]) == \
            t.judged.get("extracted", 0)
        assert t.legality == t.legality_confirmed, (t.file, [d for d in t.disagreements if d.kind == "legality"])
        main_prompt = "run" not in t.prompt.split("zero_shot")[-1]  # the reruns run1/run_1 carry the odd labels
        if main_prompt:
            assert t.legality == 0, t.file
