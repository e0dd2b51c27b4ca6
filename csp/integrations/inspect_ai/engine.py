"""A DSPy LM engine that asks the model inspect hands a solver, so csp's methods run on inspect's models.

csp's methods are synchronous DSPy programs; the solver runs one in a worker thread (anyio) and each of its
calls comes back to inspect's event loop through `anyio.from_thread`, where inspect's model, with its
retries, rate limits, usage and transcript, answers it.
"""

from __future__ import annotations

from typing import Any

import anyio.from_thread
import dspy
from dspy.lm15 import Message, Response, TextPart, Usage
from inspect_ai.model import (
    ChatMessage,
    ChatMessageAssistant,
    ChatMessageSystem,
    ChatMessageUser,
    Model,
    ModelOutput,
)

# inspect's stop reasons as DSPy's finish reasons (a reply cut at the output limit is `length` to both).
FINISH_REASONS = {"stop": "stop", "max_tokens": "length", "model_length": "length", "tool_calls": "tool_calls",
                  "content_filter": "content_filter"}


def _text(value: Any) -> str:
    if isinstance(value, str):
        return value
    return "".join(getattr(part, "text", "") or "" for part in value or ())


def chat_messages(request: Any) -> list[ChatMessage]:
    """A DSPy request's system prompt and turns as inspect chat messages."""
    messages: list[ChatMessage] = []
    if request.system:
        messages.append(ChatMessageSystem(content=_text(request.system)))
    for message in request.messages:
        text = message.text or ""
        messages.append(ChatMessageAssistant(content=text) if message.role == "assistant" else ChatMessageUser(content=text))
    return messages


def _response(output: ModelOutput) -> Response:
    usage = output.usage
    return Response(id=None, model=output.model, message=Message.assistant([TextPart(output.completion)]),
                    finish_reason=FINISH_REASONS.get(output.stop_reason, "stop"),
                    usage=Usage(input_tokens=usage.input_tokens if usage else None,
                                output_tokens=usage.output_tokens if usage else None,
                                total_tokens=usage.total_tokens if usage else None))


class InspectEngine:
    """A DSPy engine answering from an inspect Model; called from a worker thread of inspect's event loop."""

    def __init__(self, model: Model):
        self.model = model

    def __deepcopy__(self, memo: dict[int, Any]) -> InspectEngine:
        return self  # program copies share the one model, as inspect shares it between samples

    def complete(self, request: Any) -> Response:
        output = anyio.from_thread.run(self.model.generate, chat_messages(request))
        return _response(output)

    def stream(self, request: Any) -> Any:
        raise NotImplementedError("csp's methods do not stream")

    def close(self) -> None:
        pass


def inspect_lm(model: Model) -> dspy.LM:
    """A dspy.LM whose every call goes to `model` (no DSPy response cache: inspect keeps its own)."""
    return dspy.LM(f"inspect/{model}", engine=InspectEngine(model), cache=False, num_retries=0)
