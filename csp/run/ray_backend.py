"""The Ray backend (`runner.backend=ray`): a run's instances as Ray tasks; the driver writes every result.

Workers rebuild the evaluator from the run settings (cached per worker process), so neither the
oracle's custom engine nor a loaded program has to be pickled; only settings, an instance id and
the finished record with its transcript cross the wire. Results are appended by the driver alone,
so the results file keeps its exactly-once, resumable form. `runner.max_rpm` is enforced across
the whole cluster by one small actor handing out request slots.
"""

from __future__ import annotations

import threading
import time
from typing import TYPE_CHECKING, Any

from dspy.utils.callback import BaseCallback

from csp.run.settings import RunSettings

if TYPE_CHECKING:
    from csp.run.evaluation import Evaluation, Evaluator
    from csp.tasks.base import Instance

_EVALUATORS: dict[str, Evaluator] = {}
_BUILD_LOCK = threading.Lock()


class SlotGate:
    """Hands out LM request start times `interval` apart (run as one Ray actor per run)."""

    def __init__(self, max_rpm: float):
        self.interval = 60.0 / max_rpm
        self._next = time.monotonic()

    def wait_s(self) -> float:
        now = time.monotonic()
        slot = max(now, self._next)
        self._next = slot + self.interval
        return slot - now


class GateLimiter(BaseCallback):
    """A rate limiter whose slots come from the shared SlotGate actor, so the limit is cluster-wide."""

    def __init__(self, gate: Any):
        self.gate = gate

    def on_lm_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        import ray

        delay = ray.get(self.gate.wait_s.remote())
        if delay > 0:
            time.sleep(delay)


def worker_evaluator(settings_json: str, gate: Any = None) -> Evaluator:
    """This worker process's evaluator for a run, built once from the settings."""
    from csp.run.evaluation import Evaluator

    with _BUILD_LOCK:
        if settings_json not in _EVALUATORS:
            settings = RunSettings.model_validate_json(settings_json)
            limiter = GateLimiter(gate) if gate is not None else None
            _EVALUATORS[settings_json] = Evaluator(settings, limiter=limiter)
        return _EVALUATORS[settings_json]


def evaluate_remote(settings_json: str, instance_id: str, gate: Any = None) -> tuple[Any, dict[str, Any]]:
    """The body of one Ray task: evaluate one instance and hand back its record and transcript."""
    evaluator = worker_evaluator(settings_json, gate)
    return evaluator.evaluate(evaluator.instance(instance_id))


def connect(address: str | None) -> None:
    """Join the cluster at `address`, or start a local Ray instance on this machine."""
    import ray

    if ray.is_initialized():
        return
    if address:
        ray.init(address=address, log_to_driver=False)
    else:
        ray.init(include_dashboard=False, log_to_driver=False)


def run_with_ray(evaluation: Evaluation, todo: list[Instance]) -> int:
    """Evaluate `todo` as Ray tasks, at most `runner.concurrency` in flight; returns how many the
    budget left unstarted."""
    try:
        import ray
    except ImportError:
        raise ValueError("runner.backend=ray needs Ray: pip install 'csp[ray]'") from None
    from csp.run.progress import RunProgress

    settings = evaluation.settings
    connect(settings.runner.ray_address)
    settings_json = settings.model_dump_json()
    gate = ray.remote(SlotGate).remote(settings.runner.max_rpm) if settings.runner.max_rpm else None
    task = ray.remote(evaluate_remote)
    limit = settings.runner.concurrency
    budget = evaluation.budget
    queue = list(todo)
    pending: list[Any] = []
    with RunProgress(total=len(todo), enabled=settings.runner.progress, label=evaluation.label()) as progress:
        while queue or pending:
            while queue and len(pending) < limit and not budget.exhausted:
                pending.append(task.remote(settings_json, queue.pop(0).id, gate))
            if not pending:
                break
            finished, pending = ray.wait(pending, num_returns=1)
            for ref in finished:
                record, transcript = ray.get(ref)
                evaluation.finish(record, transcript)
                budget.add(record.cost_usd)  # worker LMs are metered here, when their record arrives
                progress.advance(record, budget.spent)
    return len(queue)
