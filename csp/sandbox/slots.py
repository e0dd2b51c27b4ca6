"""Pools of numbered run slots that bound how many programs run at once: the process's, or one a caller owns."""

from __future__ import annotations

import os
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar


class SlotPool:
    """Hands out the lowest free slot number below `capacity`; blocks when all are taken."""

    def __init__(self, capacity: int) -> None:
        _check(capacity)
        self._cond = threading.Condition()
        self._capacity = capacity
        self._busy: set[int] = set()

    def resize(self, capacity: int) -> None:
        """Change the bound; programs already running keep their slots."""
        _check(capacity)
        with self._cond:
            self._capacity = capacity
            self._cond.notify_all()

    @property
    def capacity(self) -> int:
        """How many programs may hold a slot at once."""
        return self._capacity

    @contextmanager
    def slot(self) -> Iterator[int]:
        """Hold one slot (its number) while the block runs."""
        with self._cond:
            while len(self._busy) >= self._capacity:
                self._cond.wait()
            number = min(set(range(len(self._busy) + 1)) - self._busy)
            self._busy.add(number)
        try:
            yield number
        finally:
            with self._cond:
                self._busy.discard(number)
                self._cond.notify()


def _check(capacity: int) -> None:
    if capacity < 1:
        raise ValueError("concurrency must be at least 1")


POOL = SlotPool(os.cpu_count() or 1)  # the process's bound, for programs run outside any `bounded_by`
_BOUND: ContextVar[SlotPool | None] = ContextVar("csp_sandbox_slots", default=None)


@contextmanager
def bounded_by(pool: SlotPool) -> Iterator[SlotPool]:
    """Programs run from this context take their slots from `pool` instead of the process's, while the block runs.

    A context variable: it holds in this thread and in threads started with a copy of its context
    (`contextvars.copy_context().run`), not in other threads. So an evaluator that owns a pool enters
    this where each instance is evaluated, and two runs in one process each keep their own bound."""
    token = _BOUND.set(pool)
    try:
        yield pool
    finally:
        _BOUND.reset(token)


def current_pool() -> SlotPool:
    """The pool a program run from here takes its slot from: the one of `bounded_by` in effect, else the process's."""
    return _BOUND.get() or POOL
