"""Why the step-wise oracle left an instance unsolved: proven by a lower bound above the step limit, or said
not to be proven, carried on the results record and printed in the run's summary."""

from __future__ import annotations

from csp.oracle import shortfall
from csp.oracle.coordination import MAX_ROUTES, PlanSearch, library_bounds
from csp.run.compose import compose_settings
from csp.run.evaluate import Evaluator
from csp.run.summary import summary_markdown
from csp.tasks.base import get_task
from csp.tasks.store import load_instances

DRONES = get_task("path_drones")
BLOCKS = get_task("blocksworld")


def _drones(instance_id: str):
    return next(i for i in load_instances("path_drones") if i.id == instance_id)


def test_a_path_instance_is_proven_unsolvable_when_the_limit_is_below_a_robots_fewest_library_moves():
    instance = _drones("t4_00")
    fewest = max(b.moves or 0 for b in library_bounds(instance))
    assert fewest >= 2
    why = shortfall.why_unsolved(DRONES, instance, fewest - 1)
    assert why.proven and why.steps_needed == fewest and why.step_limit == fewest - 1
    assert why.line().startswith(f"proven: the step limit {fewest - 1} is below the {fewest} steps")


def test_a_path_instance_without_a_coordinated_plan_is_not_proven(monkeypatch):
    instance = _drones("t4_00")
    monkeypatch.setattr(shortfall, "search_of", lambda *_: PlanSearch(steps=None, routes=MAX_ROUTES, orders=9,
                                                                      max_steps=30))
    why = shortfall.why_unsolved(DRONES, instance, 30)
    assert not why.proven
    assert why.line().startswith(f"not proven: no coordinated plan within {MAX_ROUTES} routes")


def test_a_discrete_instance_is_proven_unsolvable_below_its_optimal_references_steps():
    instance = load_instances("blocksworld")[0]
    steps = len(BLOCKS.plan_steps(instance, BLOCKS.parse(instance.reference.answer)))
    assert shortfall.why_unsolved(BLOCKS, instance, steps - 1).proven
    assert not shortfall.why_unsolved(BLOCKS, instance, steps).proven  # the limit allows the reference


def test_the_record_carries_the_reason_and_the_summary_prints_it():
    evaluator = Evaluator(compose_settings("+task=blocksworld", "method=hmas2", "model=oracle", "ids=[t1_00]",
                                           "method.max_steps.blocksworld=2"))
    record = evaluator.evaluate(evaluator.instances[0]).record
    assert not record.success_strict and record.unsolved is not None and record.unsolved.proven
    assert record.unsolved.step_limit == 2
    text = summary_markdown([record], title="t", oracle=True)
    assert "Unsolved by the step-wise oracle: 1 (1 proven impossible within the step limit)" in text
    assert f"- `t1_00`: {record.unsolved.line()}" in text


def test_a_solved_instance_carries_no_reason():
    evaluator = Evaluator(compose_settings("+task=blocksworld", "method=hmas2", "model=oracle", "ids=[t1_00]"))
    record = evaluator.evaluate(evaluator.instances[0]).record
    assert record.success_strict and record.unsolved is None
