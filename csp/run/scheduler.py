"""The one scheduling loop of a run: at most `concurrency` instances in flight, none started once the
budget (with a reserve for those in flight) is spent or the run is halted, each finished one handed
back as it arrives; threads or Ray do the work."""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from typing import Any, Protocol

from csp.run.evaluate import Evaluator, InstanceOutcome
from csp.run.limits import Budget
from csp.tasks.base import Instance


class Backend(Protocol):
    """Where instances are evaluated: started one at a time, collected as they finish."""

    def start(self, instance: Instance) -> Any:
        """Begin evaluating `instance`; a handle to collect it by."""

    def collect(self, pending: list[Any]) -> tuple[list[InstanceOutcome], list[Any]]:
        """Block until at least one handle finishes: the finished outcomes and the handles still pending."""

    def close(self) -> None:
        """Release the workers."""


class ThreadBackend:
    """Instances on a thread pool of this process, evaluated by the run's own evaluator."""

    def __init__(self, evaluator: Evaluator, workers: int):
        self.evaluator = evaluator
        self.pool = ThreadPoolExecutor(max_workers=workers)

    def start(self, instance: Instance) -> Future[InstanceOutcome]:
        return self.pool.submit(self.evaluator.evaluate, instance)

    def collect(self, pending: list[Any]) -> tuple[list[InstanceOutcome], list[Any]]:
        finished, left = wait(pending, return_when=FIRST_COMPLETED)
        return [future.result() for future in finished], [f for f in pending if f in left]

    def close(self) -> None:
        self.pool.shutdown(wait=True)

    def abandon(self) -> None:
        """Stop at once (an interrupt): nothing more starts and the instances in flight are not waited for."""
        self.pool.shutdown(wait=False, cancel_futures=True)


class Scheduler:
    """Feeds a backend the instances to evaluate, within the concurrency limit and the budget."""

    def __init__(self, backend: Backend, *, concurrency: int, budget: Budget,
                 halted: Callable[[], bool] = lambda: False):
        self.backend = backend
        self.concurrency = concurrency
        self.budget = budget
        self.halted = halted  # a fault every further call would meet too (a rejected key): start nothing more
        self.dropped = 0  # instances in flight when an interrupt stopped the run: not recorded, run again on resume

    def run(self, todo: list[Instance], on_finished: Callable[[InstanceOutcome], None]) -> int:
        """Evaluate `todo`, calling `on_finished` for each outcome in the order they finish; returns how
        many instances the budget or a halt left unstarted."""
        queue = list(todo)
        pending: list[Any] = []
        try:
            while queue or pending:
                while queue and len(pending) < self.concurrency and not self.halted() and self.budget.admits():
                    pending.append(self.backend.start(queue.pop(0)))
                    self.budget.start()
                if not pending:
                    break
                finished, pending = self.backend.collect(pending)
                for outcome in finished:
                    self.budget.finish(outcome.record.cost_usd)
                    on_finished(outcome)
        except KeyboardInterrupt:
            self.dropped = len(pending)
            if isinstance(self.backend, ThreadBackend):
                self.backend.abandon()  # waiting for the instances in flight would make Ctrl-C wait for LM calls
            else:
                self.backend.close()
            raise
        except BaseException:
            self.backend.close()
            raise
        self.backend.close()
        return len(queue)
