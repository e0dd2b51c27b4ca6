"""GEPA's stop when there is nothing left to gain: once one candidate has scored GEPA's `perfect_score` on
every train instance, no minibatch can give its reflection anything to fix.

GEPA's own `skip_perfect_score` only skips reflecting on a perfect minibatch and goes on sampling
minibatches until its metric-call budget is spent (with the oracle, 1,131 rollouts of gridworld at a
perfect score throughout). This rule is both a GEPA callback (it watches the parent's minibatch scores)
and a GEPA stopper (`gepa_kwargs.stop_callbacks`), checked before each iteration.
"""

from __future__ import annotations

import threading
from collections import deque
from typing import Any


class PerfectTrainStop:
    """Stops GEPA once some candidate has been scored perfect on each train instance."""

    def __init__(self, perfect_score: float = 1.0):
        self.perfect_score = perfect_score
        self.trainset_size: int | None = None
        self.perfect: dict[int, set[Any]] = {}  # candidate index -> train ids it scored perfect on
        self._pending: deque[list[Any]] = deque()  # minibatches sampled, waiting for their parent's scores
        self._lock = threading.Lock()
        self.stopped_by_rule = False

    # -- GEPA callback events (gepa.core.callbacks) ------------------------------------------------
    def on_minibatch_sampled(self, event: dict[str, Any]) -> None:
        with self._lock:
            self.trainset_size = int(event["trainset_size"])
            self._pending.append(list(event["minibatch_ids"]))

    def on_evaluation_end(self, event: dict[str, Any]) -> None:
        # The parent's minibatch evaluation names its candidate; a new candidate's (candidate_idx None)
        # is a proposal not yet accepted, whose scores say nothing of a candidate GEPA keeps.
        candidate = event.get("candidate_idx")
        if candidate is None or not event.get("has_trajectories"):
            return
        with self._lock:
            if not self._pending:
                return
            ids = self._pending.popleft()
            scores = list(event.get("scores") or [])
            done = self.perfect.setdefault(int(candidate), set())
            done.update(i for i, s in zip(ids, scores, strict=False) if s is not None and s >= self.perfect_score)

    # -- GEPA stopper ----------------------------------------------------------------------------------
    def __call__(self, gepa_state: Any) -> bool:
        with self._lock:
            if self.trainset_size is None:
                return False
            hit = any(len(ids) >= self.trainset_size for ids in self.perfect.values())
        if hit:
            self.stopped_by_rule = True
        return hit
