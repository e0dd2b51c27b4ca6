"""A request's text read back into the predictor call and the instance it is about, for where no call
context reaches the oracle: a call made outside `csp.context.evaluating`, or a loopback HTTP server
(csp.testing.fake_openai, the runner benchmark) answering in its own thread with only the chat-adapter
messages it was sent.

The call is the registered signature whose input and output fields the system prompt lists, with
input values read from the last user message (earlier turns may be few-shot demos of other
instances); the instance is the one whose prompt that message holds.
"""

from __future__ import annotations

import re
import typing
from typing import Any

from csp.context import PredictorCall
from csp.oracle.registry import OracleError, registered, shape_of
from csp.tasks.base import Instance
from csp.tasks.parsing import first_json_value

_INPUT_FIELDS = re.compile(r"Your input fields are:\s*(.*?)(?:Your output fields are:)", re.DOTALL)
_OUTPUT_FIELDS = re.compile(r"Your output fields are:\s*(.*?)(?:\n\s*\n|All interactions)", re.DOTALL)
_FIELD = re.compile(r"^\s*\d+\.\s*`(\w+)`", re.MULTILINE)
_CLOSING = "\n\nRespond with the corresponding output fields"


def output_fields(system: str) -> list[str]:
    """The output field names a chat-adapter system prompt asks for."""
    match = _OUTPUT_FIELDS.search(system)
    if not match:
        raise OracleError("the oracle only understands DSPy chat-adapter prompts")
    return _FIELD.findall(match.group(1))


def read_call(system: str, message: str) -> PredictorCall:
    """The predictor call a chat-adapter request makes: its registered signature and typed input values."""
    inputs = _INPUT_FIELDS.search(system)
    shape = (tuple(_FIELD.findall(inputs.group(1))) if inputs else (), tuple(output_fields(system)))
    signature = next((r.signature for r in registered() if shape_of(r.signature) == shape), None)
    if signature is None:
        raise OracleError(f"the oracle has no responder for a signature ({', '.join(shape[0])} -> "
                          f"{', '.join(shape[1])})")
    texts = _field_texts(message.split(_CLOSING)[0], shape[0])
    values = {name: _typed(text, signature.input_fields[name].annotation) for name, text in texts.items()}
    return PredictorCall(signature=signature, inputs=values)


def _field_texts(message: str, names: tuple[str, ...]) -> dict[str, str]:
    """The text of each named `[[ ## name ## ]]` field (other markers, e.g. inside a trajectory, stay in the text)."""
    marker = re.compile(r"\[\[ ## (" + "|".join(map(re.escape, names)) + r") ## \]\]") if names else None
    parts = marker.split(message) if marker else [message]
    return {parts[i]: parts[i + 1].strip() for i in range(1, len(parts) - 1, 2)}


def _typed(text: str, annotation: Any) -> Any:
    """A field's text as its declared type: strings as written, anything else as the JSON it holds."""
    if annotation is str:
        return text
    try:
        value = first_json_value(text)
    except ValueError:
        value = None
    origin = typing.get_origin(annotation) or annotation
    return value if isinstance(value, origin) else origin()


def instance_in(text: str, prompts: list[tuple[str, Instance]]) -> Instance | None:
    """The instance whose prompt `text` holds, or None."""
    return next((instance for prompt, instance in prompts if prompt in text), None)

