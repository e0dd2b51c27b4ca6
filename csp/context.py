"""The instance under evaluation, known to harness components (the oracle) without reading prompts."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

from csp.tasks.base import Instance

_CURRENT: ContextVar[Instance | None] = ContextVar("csp_current_instance", default=None)


def current_instance() -> Instance | None:
    """The instance whose evaluation this call belongs to, or None outside an evaluation."""
    return _CURRENT.get()


@contextmanager
def evaluating(instance: Instance) -> Iterator[Instance]:
    """Mark `instance` as the one being evaluated for the calls made inside the block."""
    token = _CURRENT.set(instance)
    try:
        yield instance
    finally:
        _CURRENT.reset(token)
