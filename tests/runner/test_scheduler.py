"""The one scheduling loop, over a backend of its own: the concurrency bound, the budget, finishing order."""

from __future__ import annotations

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
        return [pending[0]], pending[1:]

    def close(self) -> None:
        self.closed = True


INSTANCES = [Instance(task="gridworld", id=f"t1_{i:02d}", tier=1, seed=i) for i in range(6)]


def test_at_most_the_concurrency_is_in_flight_and_every_instance_finishes():
    budget = Budget(None)
    backend = Backend(budget, cost=0.0)
    finished: list[str] = []
    left = Scheduler(backend, concurrency=2, budget=budget).run(INSTANCES, finished.append)
    assert left == 0 and finished == [i.id for i in INSTANCES] and backend.most_in_flight == 2 and backend.closed


def test_no_instance_starts_once_the_budget_is_spent():
    budget = Budget(cap_usd=1.0)
    backend = Backend(budget, cost=0.5)  # the second finished instance reaches the cap
    finished: list[str] = []
    left = Scheduler(backend, concurrency=2, budget=budget).run(INSTANCES, finished.append)
    # Two started at once, a third when the first finished ($0.50); none after the second ($1.00).
    assert backend.started == ["t1_00", "t1_01", "t1_02"] and finished == backend.started
    assert left == 3 and backend.closed
