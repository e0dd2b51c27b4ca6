"""`python -m csp.tasks export`: instances and references in separate files, JSONL and Parquet read back alike."""

from __future__ import annotations

import json

import pytest

from csp.cli.tasks import main
from csp.tasks.base import get_task
from csp.tasks.store import load_instances


def _rows(path):
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_jsonl_export_keeps_references_out_of_the_instance_file(tmp_path, capsys):
    assert main(["export", "gridworld", "--out", str(tmp_path)]) == 0
    instances = _rows(tmp_path / "gridworld.test.jsonl")
    references = _rows(tmp_path / "gridworld.test.references.jsonl")
    stored = load_instances("gridworld")
    assert [r["id"] for r in instances] == [i.id for i in stored]
    first = stored[0]
    assert instances[0]["prompt"] == get_task("gridworld").prompt(first)
    assert instances[0]["tier"] == first.tier and instances[0]["benchmark_version"] is not None
    # The reference answer appears nowhere in the instance file, only in its own.
    assert first.reference is not None
    assert first.reference.answer not in (tmp_path / "gridworld.test.jsonl").read_text()
    assert references[0] == {"id": first.id, "task": "gridworld", "split": "test", "answer": first.reference.answer,
                             "cost": first.reference.cost, "lower_bound": first.reference.lower_bound,
                             "proven": first.reference.proven, "bound_method": first.reference.bound_method,
                             "solver": first.reference.solver}
    assert f"{len(stored)} instances ->" in capsys.readouterr().out


def test_parquet_export_reads_back_as_the_jsonl_one(tmp_path):
    pq = pytest.importorskip("pyarrow.parquet", reason="parquet export needs pyarrow (the export extra)")
    assert main(["export", "blocksworld", "--out", str(tmp_path)]) == 0
    assert main(["export", "blocksworld", "--format", "parquet", "--out", str(tmp_path)]) == 0
    table = pq.read_table(tmp_path / "blocksworld.test.parquet").to_pylist()
    rows = _rows(tmp_path / "blocksworld.test.jsonl")
    assert [{**r, "problem": json.loads(r["problem"])} for r in table] == rows
    refs = pq.read_table(tmp_path / "blocksworld.test.references.parquet").to_pylist()
    assert refs == _rows(tmp_path / "blocksworld.test.references.jsonl")


@pytest.mark.parametrize("argv, message", [
    (["export", "nosuch"], "unknown task"),
    (["export", "gridworld", "--split", "nosplit"], "no split 'nosplit'"),
    (["export", "gridworld", "--format", "csv"], "invalid choice"),
])
def test_bad_input_is_one_line_and_exit_2(argv, message, capsys, tmp_path):
    assert main([*argv, "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1
