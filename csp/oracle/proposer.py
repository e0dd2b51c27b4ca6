"""The oracle's stand-in for prompt-writing roles (MIPRO's proposer, GEPA's reflection): one fixed,
neutral proposal for every output field, so optimisation plumbing runs offline. Not an LLM."""

from __future__ import annotations

from typing import Any

from dspy.adapters.chat_adapter import ChatAdapter, FieldInfoWithName
from dspy.lm15 import Message, Response, TextPart, Usage
from dspy.signatures.field import OutputField

from csp.oracle.wire import output_fields

PROPOSAL = "Solve the planning task exactly as the question states, and give the answer in its format."


class FixedProposalEngine:
    """A dspy.LM engine answering any signature with the same neutral instruction."""

    def complete(self, request: Any) -> Response:
        system = request.system if isinstance(request.system, str) else "".join(p.text for p in request.system or [])
        fields = output_fields(system)
        text = ChatAdapter().format_field_with_value(
            {FieldInfoWithName(name=name, info=OutputField()): PROPOSAL for name in fields})
        return Response(id=None, model="oracle-proposer", message=Message.assistant([TextPart(text)]),
                        finish_reason="stop", usage=Usage(input_tokens=0, output_tokens=0, total_tokens=0))

    def stream(self, request: Any) -> Any:
        raise NotImplementedError("the oracle proposer does not stream")

    def close(self) -> None:
        pass
