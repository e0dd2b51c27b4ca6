"""The paper's Table I comes from each family's declaration (`offers.published_figures`), never from a list of task names in the report."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from csp.report import published as pub
from csp.tasks.base import FamilyOffers, PublishedFigures, all_task_names, get_task, task_names


def test_each_declared_row_has_every_method_and_its_own_place() -> None:
    rows = {name: get_task(name).offers.published_figures for name in task_names()}
    declared = {name: figures for name, figures in rows.items() if figures is not None}
    assert sorted(f.row for f in declared.values()) == list(range(1, len(declared) + 1))
    for figures in declared.values():
        assert set(figures.success_pct) == set(pub.METHODS)


def test_the_report_names_no_task() -> None:
    source = Path(pub.__file__).read_text()
    strings = {node.value for node in ast.walk(ast.parse(source)) if isinstance(node, ast.Constant)
               and isinstance(node.value, str)}
    assert strings & set(all_task_names()) == set()


def test_a_family_that_declares_a_row_is_in_the_table(monkeypatch: pytest.MonkeyPatch) -> None:
    gridworld = type(get_task("gridworld"))

    class Declared(gridworld):  # type: ignore[misc, valid-type]  # a class read at run time from the registry
        offers = FamilyOffers(published_figures=PublishedFigures(row=1, success_pct=dict.fromkeys(pub.METHODS, 12.5)))

    monkeypatch.setattr("csp.tasks.base.task_names", lambda: ["gridworld"])
    monkeypatch.setattr("csp.tasks.base.get_task", lambda name: Declared())
    pub._table_i.cache_clear()
    try:
        assert pub.paper_tasks() == ("gridworld",) and pub.table_i("gridworld", "saycan") == 12.5
        assert pub.table_i("boxnet", "csp") is None
    finally:
        pub._table_i.cache_clear()
