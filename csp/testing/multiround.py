"""A loopback responder that keeps the CSP loop going for every round: the oracle's answers, SteerLLM's decision always `continue`."""

from __future__ import annotations

import re
from typing import Any

from csp.testing.fake_openai import Reply, Responder

_DECISION = re.compile(r"(\[\[ ## decision ## \]\]\s*)(\w+)")


def always_continue(responder: Responder) -> Responder:
    """`responder`, with every steering decision turned into `continue`, so a run makes all its rounds."""

    def respond(body: dict[str, Any]) -> Reply:
        reply = responder(body)
        reply.content = _DECISION.sub(r"\1continue", reply.content)
        return reply

    return respond
