"""Which oracle responder answers which DSPy signature: each responder registers for the signatures it answers.

A signature is known by its shape, the names of its input and output fields as declared: compiled
programs rewrite instructions and demos (a new signature class each time) but keep the fields, and the
toolkit methods' signatures differ from the plain ones only in their instructions. A signature whose
shape no responder registered is an OracleError naming it, never a guessed answer.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import dspy
from pydantic import BaseModel, ConfigDict

Shape = tuple[tuple[str, ...], tuple[str, ...]]


class OracleError(RuntimeError):
    """A request the oracle cannot answer (no instance to answer about, or a signature it has no responder for)."""


# Called as `respond(task, instance, **inputs)`: the predictor's input values as keyword arguments (each
# responder declares those it reads, typed as the signature declares them); returns output values by field.
Responder = Callable[..., dict[str, Any]]


class Registered(BaseModel):
    """A responder and the signature it registered for (named in errors)."""

    model_config = ConfigDict(arbitrary_types_allowed=True, frozen=True)

    signature: type[dspy.Signature]
    respond: Responder


_RESPONDERS: dict[Shape, Registered] = {}


def shape_of(signature: type[dspy.Signature]) -> Shape:
    """The names of a signature's input and output fields, in declared order."""
    return tuple(signature.input_fields), tuple(signature.output_fields)


def describe(signature: type[dspy.Signature]) -> str:
    """A signature as errors name it: its class name and fields."""
    inputs, outputs = shape_of(signature)
    return f"{signature.__name__} ({', '.join(inputs)} -> {', '.join(outputs)})"


def responds_to(*signatures: type[dspy.Signature]) -> Callable[[Responder], Responder]:
    """Register the decorated responder for `signatures` (two responders for one shape is an error)."""
    def register(respond: Responder) -> Responder:
        for signature in signatures:
            shape = shape_of(signature)
            known = _RESPONDERS.get(shape)
            if known is not None and known.respond is not respond:
                raise ValueError(f"{describe(signature)} already has a responder, for {describe(known.signature)}")
            _RESPONDERS[shape] = Registered(signature=signature, respond=respond)
        return respond
    return register


def responder_for(signature: type[dspy.Signature]) -> Responder:
    """The responder registered for `signature`'s shape, or an OracleError naming the signature."""
    known = _RESPONDERS.get(shape_of(signature))
    if known is None:
        raise OracleError(f"the oracle has no responder for signature {describe(signature)}")
    return known.respond


def has_responder(signature: type[dspy.Signature]) -> bool:
    """Whether the oracle can answer `signature`."""
    return shape_of(signature) in _RESPONDERS


def registered() -> list[Registered]:
    """Every registered responder with its signature (for readers of a request's text)."""
    return list(_RESPONDERS.values())
