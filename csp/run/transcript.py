"""The transcript of one instance (`transcripts/<id>.json`): the prompt, the method's answer and trace,
every LM call with its role, and both verdicts."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field, SerializerFunctionWrapHandler, model_serializer

from csp.faults import Fault
from csp.lm import entry_tokens, finish_reason, is_cached, real_cost
from csp.methods.result import Transcript
from csp.provenance import RoleModel
from csp.tasks.base import Verdict


class CachedUsage(BaseModel):
    """The tokens of the original reply a cache-served call replayed."""

    prompt_tokens: int
    completion_tokens: int


class LMCall(BaseModel):
    """One LM call as the transcript keeps it, tagged with the role that made it.

    Messages, outputs and usage are the provider's wire data, kept as DSPy's history holds them.
    """

    role: str
    model: str | None = None
    response_model: str | None = None
    messages: Any = None
    outputs: Any = None
    usage: Any = None
    cost: float = Field(description="real spend: 0 for a call DSPy's cache answered")
    cached: bool = False
    finish_reason: str | None = Field(default=None, description="why the reply stopped: stop, length (cut at "
                                      "max_tokens), tool_calls, content_filter; None where the provider gave none")
    max_tokens: int | None = Field(default=None, description="the output limit sent, when the call set its own")
    timestamp: str | None = None
    cached_usage: CachedUsage | None = Field(default=None, description="a cached call's original usage")
    cached_cost: float | None = Field(default=None, description="a cached call's original price")

    @model_serializer(mode="wrap")
    def _without_cache_fields(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        data: dict[str, Any] = handler(self)
        if not self.cached:  # a call the provider served has no original reply to speak of
            data.pop("cached_usage", None)
            data.pop("cached_cost", None)
        return data

    @classmethod
    def of(cls, role: str, entry: dict[str, Any]) -> LMCall:
        """One DSPy history entry as a transcript call."""
        call = cls(role=role, model=entry.get("model"), response_model=entry.get("response_model"),
                   messages=entry.get("messages"), outputs=entry.get("outputs"), usage=entry.get("usage"),
                   cost=real_cost(entry), cached=is_cached(entry), timestamp=entry.get("timestamp"),
                   finish_reason=entry.get("finish_reason") or finish_reason(entry),
                   max_tokens=(entry.get("kwargs") or {}).get("max_tokens"))
        if call.cached:
            tokens_in, tokens_out = entry_tokens(entry)
            call.cached_usage = CachedUsage(prompt_tokens=tokens_in, completion_tokens=tokens_out)
            call.cached_cost = entry.get("cost")
        return call


class InstanceTranscript(BaseModel):
    """Everything one instance's evaluation said and did, stored beside its results line."""

    instance_id: str
    task: str
    method: str
    model: str
    is_oracle: bool
    method_label: str | None = None
    roles: dict[str, RoleModel] = Field(default_factory=dict)
    prompt: str
    variant: str = "plain"
    answer: str | None = None
    program_output: str | None = None
    response_text: str | None = None
    trace: Transcript = Field(default_factory=Transcript, description="the method's steps, in order")
    calls: list[LMCall] = Field(default_factory=list)
    strict: Verdict
    paper: Verdict
    error: str | None = None
    fault: Fault | None = Field(default=None, description="the fault that ended the method, if one did")
    error_trace: str | None = Field(default=None, description="where the method failed (innermost frames)")
