"""The call in progress, known to harness components (the oracle) without reading prompts: the instance
under evaluation and the DSPy predictor asking, with its signature and input values.

Both live in context variables, so they follow the call into nested code but reach other threads only
through `contextvars.copy_context`.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar, Token
from typing import Any

import dspy
from dspy.signatures.signature import ensure_signature
from dspy.utils.callback import BaseCallback
from pydantic import BaseModel, ConfigDict

from csp.tasks.base import Instance

# Innermost last: a closed loop evaluates re-planned scenes inside the evaluation of their instance.
_INSTANCES: ContextVar[tuple[Instance, ...]] = ContextVar("csp_instances", default=())


class PredictorCall(BaseModel):
    """One DSPy predictor's call in progress: the signature it asks with and the input values it was given."""

    model_config = ConfigDict(arbitrary_types_allowed=True, frozen=True)

    signature: type[dspy.Signature]
    inputs: dict[str, Any]


_CALL: ContextVar[PredictorCall | None] = ContextVar("csp_predictor_call", default=None)


def current_instance() -> Instance | None:
    """The instance this call is about (a closed loop's scene as it is now), or None outside an evaluation."""
    stack = _INSTANCES.get()
    return stack[-1] if stack else None


def evaluated_instance() -> Instance | None:
    """The instance whose evaluation this call belongs to (the outermost), or None outside an evaluation."""
    stack = _INSTANCES.get()
    return stack[0] if stack else None


def current_call() -> PredictorCall | None:
    """The DSPy predictor whose LM call this is, or None (outside an evaluation, or a call made without one)."""
    return _CALL.get()


class RecordPredictorCalls(BaseCallback):
    """A DSPy callback keeping the predictor in progress in `current_call()` while it runs."""

    def __init__(self) -> None:
        self._tokens: dict[str, Token[PredictorCall | None]] = {}

    def on_module_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        if not isinstance(instance, dspy.Predict):
            return
        kwargs = dict(inputs.get("kwargs") or {})
        signature = ensure_signature(kwargs.pop("signature", instance.signature))
        values = {name: value for name, value in kwargs.items() if name in signature.input_fields}
        self._tokens[call_id] = _CALL.set(PredictorCall(signature=signature, inputs=values))

    def on_module_end(self, call_id: str, outputs: Any | None, exception: Exception | None = None) -> None:
        token = self._tokens.pop(call_id, None)
        if token is not None:
            _CALL.reset(token)


_RECORDER = RecordPredictorCalls()


@contextmanager
def evaluating(instance: Instance) -> Iterator[Instance]:
    """Mark `instance` as the one being evaluated, and record the predictors called, inside the block."""
    token = _INSTANCES.set((*_INSTANCES.get(), instance))
    callbacks = list(dspy.settings.get("callbacks") or [])
    try:
        with dspy.context(callbacks=callbacks if _RECORDER in callbacks else [*callbacks, _RECORDER]):
            yield instance
    finally:
        _INSTANCES.reset(token)
