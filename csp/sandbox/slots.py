"""A resizable pool of numbered run slots: bounds how many programs run at once."""

from __future__ import annotations

import os
import threading
from collections.abc import Iterator
from contextlib import contextmanager


class SlotPool:
    """Hands out the lowest free slot number below `capacity`; blocks when all are taken."""

    def __init__(self, capacity: int) -> None:
        self._cond = threading.Condition()
        self._capacity = capacity
        self._busy: set[int] = set()

    def resize(self, capacity: int) -> None:
        if capacity < 1:
            raise ValueError("concurrency must be at least 1")
        with self._cond:
            self._capacity = capacity
            self._cond.notify_all()

    @property
    def capacity(self) -> int:
        return self._capacity

    @contextmanager
    def slot(self) -> Iterator[int]:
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


POOL = SlotPool(os.cpu_count() or 1)
