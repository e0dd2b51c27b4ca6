"""An instance page shows a plan's facts when the task offers them (a `FactTask`), and reads nothing otherwise."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import pytest

from csp.report.instance_page import _fact_states
from csp.tasks.base import FactTask, get_task
from csp.tasks.facts import FactChanges, StepChange
from csp.tasks.store import find_instance


def _entry(task: str, instance_id: str) -> Any:
    """The part of a report entry the facts section reads: which instance of which task."""
    return SimpleNamespace(record=SimpleNamespace(task=task, instance_id=instance_id, split="test"))


def test_a_pddl_plan_is_shown_as_its_facts() -> None:
    answer = find_instance("pddl_hanoi", "t1_00").reference.answer
    html = _fact_states(_entry("pddl_hanoi", "t1_00"), answer)
    assert "Static facts" in html and html.count("smaller(d1, d2)") == 1  # static: shown once, not per step
    assert html.count('<td class="added">') == len(get_task("pddl_hanoi").parse(answer).steps)


def test_any_family_offering_facts_gets_them_on_its_page(monkeypatch: pytest.MonkeyPatch) -> None:
    gridworld = type(get_task("gridworld"))

    class WithFacts(gridworld):  # type: ignore[misc, valid-type]  # a class read at run time from the registry
        def plan_facts(self, instance: Any, answer: str | None) -> FactChanges:
            return FactChanges(static=[f"grid({instance.id})"], initial=[],
                               steps=[StepChange(heading=f"step 1: {answer}", added=["at(r1)"], deleted=[])])

    monkeypatch.setattr("csp.tasks.base.get_task", lambda name: WithFacts())
    html = _fact_states(_entry("gridworld", "t1_00"), "MOVE-R1")
    assert "grid(t1_00)" in html and "step 1: MOVE-R1" in html and "at(r1)" in html


def test_a_family_without_facts_shows_none_and_reads_no_instance(monkeypatch: pytest.MonkeyPatch) -> None:
    def unreadable(*args: Any, **kwargs: Any) -> None:
        raise AssertionError("the instance was read for a task that offers no facts")

    monkeypatch.setattr("csp.tasks.store.find_instance", unreadable)
    assert not isinstance(get_task("gridworld"), FactTask)
    assert _fact_states(_entry("gridworld", "t1_00"), "anything") == ""
