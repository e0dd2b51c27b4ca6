"""The one scheduling loop, over a backend of its own: the concurrency bound, the budget, finishing order."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

from csp.run.limits import Budget
from csp.run.scheduler import Scheduler
from csp.tasks.base import Instance


class Backend:
    """A backend finishing instances one per collect, oldest first; each costs `cost` dollars."""

    def __init__(self, budget: Budget, cost: float):
        self.budget, self.cost = budget, cost
        self.started: list[str] = []
        self.most_in_flight = 0
        self.closed = False

    def start(self, instance: Instance) -> Any:
        self.started.append(instance.id)
        return instance.id

    def collect(self, pending: list[Any]) -> tuple[list[Any], list[Any]]:
        self.most_in_flight = max(self.most_in_flight, len(pending))
        self.budget.add(self.cost)
        # What a scheduler reads of an outcome: the instance's record and its cost.
        return [SimpleNamespace(record=SimpleNamespace(instance_id=pending[0], cost_usd=self.cost))], pending[1:]

    def close(self) -> None:
        self.closed = True


INSTANCES = [Instance(task="gridworld", id=f"t1_{i:02d}", tier=1, seed=i) for i in range(6)]


def test_at_most_the_concurrency_is_in_flight_and_every_instance_finishes():
    budget = Budget(None)
    backend = Backend(budget, cost=0.0)
    finished: list[str] = []
    left = Scheduler(backend, concurrency=2, budget=budget).run(INSTANCES, lambda o: finished.append(o.record.instance_id))
    assert left == 0 and finished == [i.id for i in INSTANCES] and backend.most_in_flight == 2 and backend.closed


def test_no_instance_starts_once_the_budget_is_spent():
    budget = Budget(cap_usd=1.0)
    backend = Backend(budget, cost=0.5)  # the second finished instance reaches the cap
    finished: list[str] = []
    left = Scheduler(backend, concurrency=2, budget=budget).run(INSTANCES, lambda o: finished.append(o.record.instance_id))
    # Two started at once; when the first finished ($0.50 spent, $0.50 a piece), the one still in flight
    # is expected to spend the rest, so no third started; the second reached the cap ($1.00) exactly.
    assert backend.started == ["t1_00", "t1_01"] and finished == backend.started
    assert left == 4 and backend.closed and budget.spent == 1.0


def test_the_first_wave_reserves_an_estimate_per_instance_in_flight():
    """With $1 to spend and $0.30 expected per instance, at most three are in flight before any finishes."""
    budget = Budget(cap_usd=1.0, first_estimate_usd=0.3)
    backend = Backend(budget, cost=0.3)
    Scheduler(backend, concurrency=8, budget=budget).run(INSTANCES, lambda o: None)
    assert backend.most_in_flight == 3
    assert budget.spent <= 1.0 + 0.3  # past the cap by at most what was in flight when it was reached


def test_a_halt_starts_nothing_more_and_collects_what_is_in_flight():
    budget = Budget(None)
    backend = Backend(budget, cost=0.0)
    finished: list[str] = []
    left = Scheduler(backend, concurrency=2, budget=budget, halted=lambda: bool(finished)).run(
        INSTANCES, lambda o: finished.append(o.record.instance_id))
    assert backend.started == ["t1_00", "t1_01"] and finished == ["t1_00", "t1_01"] and left == 4
