"""The Ray backend (`runner.backend=ray`): a run's instances as Ray tasks; the driver writes every result.

Workers rebuild the evaluator from the run settings (cached per worker process), so neither the
oracle's custom engine nor a loaded program has to be pickled; only settings, an instance id and
the finished outcome cross the wire. Results are appended by the driver alone, so the results file
keeps its exactly-once, resumable form. `runner.max_rpm` is enforced across the whole cluster by
one SlotGate actor that every worker's rate limiter asks for its request slots.
"""

from __future__ import annotations

import threading
from functools import partial
from typing import Any

from csp.run.evaluate import Evaluator, InstanceOutcome
from csp.run.limits import Budget, RateLimiter, SlotGate
from csp.run.settings import RunSettings
from csp.tasks.base import Instance

_EVALUATORS: dict[str, Evaluator] = {}
_BUILD_LOCK = threading.Lock()


def _gate_wait(gate: Any) -> float:
    """Seconds until the next request slot the run's SlotGate actor hands out."""
    import ray

    delay: float = ray.get(gate.wait_s.remote())
    return delay


def worker_evaluator(settings_json: str, gate: Any = None) -> Evaluator:
    """This worker process's evaluator for a run, built once from the settings."""
    with _BUILD_LOCK:
        if settings_json not in _EVALUATORS:
            settings = RunSettings.model_validate_json(settings_json)
            callbacks = [RateLimiter(partial(_gate_wait, gate))] if gate is not None else []
            _EVALUATORS[settings_json] = Evaluator(settings, callbacks=callbacks)
        return _EVALUATORS[settings_json]


def evaluate_remote(settings_json: str, instance_id: str, gate: Any = None) -> InstanceOutcome:
    """The body of one Ray task: evaluate one instance and hand back its outcome."""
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
        ray.init(address="local", include_dashboard=False, log_to_driver=False)  # never a leftover cluster


class RayBackend:
    """Instances as Ray tasks on the cluster at `runner.ray_address` (or a local instance)."""

    def __init__(self, settings: RunSettings, budget: Budget):
        try:
            import ray
        except ImportError:
            raise ValueError("runner.backend=ray needs Ray: pip install 'csp[ray]'") from None
        self.ray = ray
        connect(settings.runner.ray_address)
        self.settings_json = settings.model_dump_json()
        self.gate: Any = ray.remote(SlotGate).remote(settings.runner.max_rpm) if settings.runner.max_rpm else None
        self.task = ray.remote(evaluate_remote)
        self.budget = budget

    def start(self, instance: Instance) -> Any:
        return self.task.remote(self.settings_json, instance.id, self.gate)

    def collect(self, pending: list[Any]) -> tuple[list[InstanceOutcome], list[Any]]:
        finished, left = self.ray.wait(pending, num_returns=1)
        outcomes: list[InstanceOutcome] = [self.ray.get(ref) for ref in finished]
        for outcome in outcomes:
            self.budget.add(outcome.record.cost_usd)  # worker LMs are metered here, when their record arrives
        return outcomes, left

    def close(self) -> None:
        if self.gate is not None:
            self.ray.kill(self.gate)
