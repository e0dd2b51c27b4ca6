"""Fault classes: why an instance ended without its plan being judged, told as a model or an infrastructure fault.

A *model* fault is the model's own reply: cut at the output limit (`truncated`), not readable as the
signature's fields (`unparseable`), refused, or a question longer than its context. The instance is
evaluated and failed, like any wrong plan. An *infrastructure* fault is the road to the model:
connection refused, DNS, TLS, timeout, 5xx or rate limit after the retries, a rejected key, an
exhausted quota, an unknown model, a harness error. It is not a result: the instance is not finished
(a resumed run tries it again) and success rates leave it out. Auth, quota and unknown-model faults
are *fatal*: every further call would fail the same way, so the run stops at once.

`classify` reads the exception DSPy raised (with the LiteLLM, OpenAI SDK, httpx and socket errors it
was raised from) and writes one line that names the address and what to check.
"""

from __future__ import annotations

import socket
import ssl
from collections import Counter
from collections.abc import Iterable, Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Literal, get_args

from pydantic import BaseModel, Field

FaultKind = Literal["model", "infrastructure"]
ModelReason = Literal["truncated", "unparseable", "refused", "context_length"]
InfrastructureReason = Literal["connection_refused", "dns", "tls", "connection", "timeout", "server_error",
                               "rate_limit", "auth", "permission", "quota", "model_not_found", "invalid_request",
                               "harness_error"]
MODEL_REASONS: frozenset[str] = frozenset(get_args(ModelReason))
# Faults every further call would meet the same way: the run stops at once instead of failing each instance.
FATAL_REASONS = frozenset({"auth", "permission", "quota", "model_not_found"})

# Where a provider's API lives when a config sets no api_base, for messages that name the address.
DEFAULT_ADDRESSES = {"openai": "https://api.openai.com/v1", "anthropic": "https://api.anthropic.com",
                     "mistral": "https://api.mistral.ai/v1"}


class Fault(BaseModel):
    """Why one instance (or one LM call) ended without a judged plan: its class, reason and a one-line message."""

    kind: FaultKind
    reason: str = Field(description="truncated, unparseable, refused, context_length (model); connection_refused, "
                        "dns, tls, connection, timeout, server_error, rate_limit, auth, permission, quota, "
                        "model_not_found, invalid_request, harness_error (infrastructure)")
    message: str = Field(description="one line for the user: what happened, the address, what to check")
    role: str | None = Field(default=None, description="the role whose call failed (task, check, steer)")
    model: str | None = Field(default=None, description="the model config's id")
    api_base: str | None = Field(default=None, description="the address the call went to")
    status: int | None = Field(default=None, description="the HTTP status, when there was one")
    detail: str | None = Field(default=None, description="the underlying error texts, innermost last")

    @property
    def fatal(self) -> bool:
        """Whether every further call would fail the same way (the run stops at once)."""
        return self.reason in FATAL_REASONS

    @property
    def is_infrastructure(self) -> bool:
        return self.kind == "infrastructure"


class TruncatedReply(Exception):
    """A reply cut at the output limit (`finish_reason=length`, Anthropic's `stop_reason=max_tokens`)."""

    def __init__(self, max_tokens: int | None, *, retried: bool = False):
        self.max_tokens = max_tokens
        self.retried = retried
        again = " (and again after a retry with the limit doubled)" if retried else ""
        super().__init__(f"cut at the output limit of {max_tokens} tokens{again}")


class CallOrigin(BaseModel):
    """Which role's model made a failed call, attached to the exception by the LM that raised it."""

    role: str | None = None
    model_id: str
    api_base: str | None = None
    key_env: str | None = None
    sent_model: str | None = None
    provider: str | None = None
    num_retries: int = 0
    timeout_s: float | None = None

    @property
    def address(self) -> str:
        """The address the call went to, as the user would write it."""
        if self.api_base:
            return self.api_base
        return DEFAULT_ADDRESSES.get(self.provider or "", f"the {self.provider or 'provider'} API")


ORIGIN_ATTR = "csp_call_origin"
# The latest LM call of the evaluation in progress: an adapter's parse error is raised after the LM
# returned, so it carries no origin of its own; the call it failed to read is the latest one.
_LATEST_CALL: ContextVar[list[CallOrigin] | None] = ContextVar("latest_call", default=None)


@contextmanager
def tracking_calls() -> Iterator[None]:
    """Remember, inside the block, which role's model made the latest call (for faults that carry no origin)."""
    token = _LATEST_CALL.set([])
    try:
        yield
    finally:
        _LATEST_CALL.reset(token)


def note_call(origin: CallOrigin) -> None:
    """An LM call is being made by `origin` (kept only inside `tracking_calls`)."""
    latest = _LATEST_CALL.get()
    if latest is not None:
        latest[:] = [origin]


def attach_origin(exc: BaseException, origin: CallOrigin) -> None:
    """Mark an exception with the call it came from (the first mark wins: the innermost LM)."""
    if getattr(exc, ORIGIN_ATTR, None) is None:
        try:
            setattr(exc, ORIGIN_ATTR, origin)
        except AttributeError:  # an exception type with __slots__: classified without its origin
            pass


def chain(exc: BaseException) -> Iterator[BaseException]:
    """The exception and every exception it was raised from or during, outermost first."""
    seen: set[int] = set()
    todo: list[BaseException] = [exc]
    while todo:
        current = todo.pop(0)
        if id(current) in seen:
            continue
        seen.add(id(current))
        yield current
        todo += [e for e in (current.__cause__, current.__context__) if e is not None]


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return f"{type(exc).__name__}: {text.splitlines()[0] if text else ''}".strip()


# Where the errors of the road to a model come from: the LM clients, HTTP and the operating system's network.
_ROAD_MODULES = ("dspy._vendor.lm15", "litellm", "openai", "anthropic", "httpx", "httpcore")


def on_the_road(error: BaseException) -> bool:
    """Whether an error was raised by the LM client, the HTTP stack or the network, not by the harness.

    Only these are read for an infrastructure fault: any other exception's message may quote a model's
    reply, and a reply that says "connection refused" must not pass for an outage (and go unscored)."""
    kind = type(error)
    return (isinstance(error, OSError) or kind.__module__.startswith(_ROAD_MODULES)
            or (kind.__module__ == "dspy.utils.exceptions"
                and (kind.__name__.startswith("LM") or kind.__name__ == "ContextWindowExceededError")))


def _status(errors: list[BaseException]) -> int | None:
    for error in errors:
        status = getattr(error, "status", None) or getattr(error, "status_code", None)
        if isinstance(status, int) and 100 <= status <= 599:
            return status
    return None


def _names(errors: list[BaseException]) -> set[str]:
    return {type(error).__name__ for error in errors}


def _text(errors: list[BaseException]) -> str:
    return " ".join(str(error) for error in errors).lower()


def _parse_failures(exc: BaseException) -> list[str]:
    """Every adapter's parse failure in the chain: the chat adapter's and the JSON fallback's, in order."""
    failures = []
    for error in reversed(list(chain(exc))):
        if type(error).__name__ == "AdapterParseError":
            adapter = getattr(error, "adapter_name", "adapter")
            response = str(getattr(error, "lm_response", "") or "")
            # The first line of DSPy's message says what was missing; the reply itself is in the transcript.
            why = str(error).split("Adapter ")[0].strip().splitlines()
            failures.append(f"{adapter}: {why[0] if why else 'could not parse the reply'}"
                            f" (reply of {len(response)} characters)")
    return failures


def classify(exc: BaseException, origin: CallOrigin | None = None) -> Fault:
    """The fault an exception from an instance's evaluation stands for, with its one-line message."""
    origin = origin or getattr(exc, ORIGIN_ATTR, None)
    if origin is None:
        origin = next((o for e in chain(exc) if (o := getattr(e, ORIGIN_ATTR, None)) is not None), None)
    if origin is None and (latest := _LATEST_CALL.get()):
        origin = latest[0]
    errors = [e for e in chain(exc) if on_the_road(e)]
    names, text, status = _names(errors), _text(errors), _status(errors)
    detail = " <- ".join(_first_line(e) for e in chain(exc))[:4000]
    where = origin.address if origin else "the provider"
    who = f"model config {origin.model_id!r}" if origin else "the model"
    key = f"${origin.key_env}" if origin and origin.key_env else "the key (model.api_key_env)"
    retries = origin.num_retries if origin else 0
    after = f" after {retries} {'retry' if retries == 1 else 'retries'}" if retries else ""

    def fault(kind: FaultKind, reason: str, message: str) -> Fault:
        return Fault(kind=kind, reason=reason, message=message, role=origin.role if origin else None,
                     model=origin.model_id if origin else None, api_base=origin.address if origin else None,
                     status=status, detail=detail)

    role = f"{origin.role} model" if origin and origin.role else "model"
    # -- the model's own reply -----------------------------------------------------------------------
    if any(isinstance(e, TruncatedReply) for e in chain(exc)):
        cut = next(e for e in chain(exc) if isinstance(e, TruncatedReply))
        return fault("model", "truncated", f"the {role}'s reply was {cut}; raise model.max_tokens "
                     "or set model.on_truncation=retry")
    if "AdapterParseError" in _names(list(chain(exc))):
        failures = _parse_failures(exc)
        return fault("model", "unparseable", f"the {role}'s reply could not be read as the signature's fields: "
                     + "; then ".join(failures))
    if "ContextWindowExceededError" in names or "ContextLengthError" in names:
        return fault("model", "context_length", f"the question does not fit the context window of {who}")
    if "ContentPolicyViolationError" in names or "content_filter" in text or "content management policy" in text:
        return fault("model", "refused", f"{where} refused to answer (content policy) for {who}")
    # -- the road to the model -----------------------------------------------------------------------
    if not errors:
        return fault("infrastructure", "harness_error", "the evaluation failed outside the model's reply: "
                     f"{_first_line(exc)}")
    if any(isinstance(e, ConnectionRefusedError) for e in errors) or "connection refused" in text:
        return fault("infrastructure", "connection_refused", f"connection refused by {where}{after}: is the server "
                     f"running and listening there? (model.api_base of {who})")
    if any(isinstance(e, socket.gaierror) for e in errors) or "name or service not known" in text \
            or "nodename nor servname" in text or "temporary failure in name resolution" in text:
        return fault("infrastructure", "dns", f"cannot resolve the host of {where}: check the address "
                     f"(model.api_base of {who}) and this machine's DNS")
    if any(isinstance(e, ssl.SSLError) for e in errors) or "certificate_verify_failed" in text or "[ssl:" in text:
        return fault("infrastructure", "tls", f"TLS handshake with {where} failed: check http vs https in the "
                     "address and the certificates (SSL_CERT_FILE)")
    if "LMAuthError" in names or status in (401, 403):
        if status == 403 or "PermissionDeniedError" in names:
            return fault("infrastructure", "permission", f"{where} refused access (403) to {who}: the key in {key} "
                         f"lacks permission for {origin.sent_model if origin else 'this model'}")
        return fault("infrastructure", "auth", f"{where} rejected the API key (401) of {who}: check the key in {key}")
    if ("LMBillingError" in names or status == 402 or "insufficient_quota" in text
            or "exceeded your current quota" in text or "credit balance is too low" in text):
        return fault("infrastructure", "quota", f"{where}: the quota or credit of the key in {key} is exhausted "
                     f"({who}); check the account's billing")
    if "LMUnsupportedModelError" in names or status == 404:
        return fault("infrastructure", "model_not_found", f"{where} has no model "
                     f"{origin.sent_model if origin else ''!s} (404): check model.name of {who}")
    if "LMRateLimitError" in names or status == 429:
        return fault("infrastructure", "rate_limit", f"{where} kept rate-limiting{after} (429): lower "
                     "runner.max_rpm or runner.concurrency, or raise model.num_retries")
    if "LMTimeoutError" in names or any(isinstance(e, TimeoutError) for e in errors) or "timed out" in text:
        limit = f"{origin.timeout_s:g} s" if origin and origin.timeout_s else "the time limit"
        return fault("infrastructure", "timeout", f"no reply from {where} within {limit}{after}: check the server's "
                     "load, or raise model.timeout_s")
    if "LMTransportError" in names or "APIConnectionError" in names or "connection error" in text:
        return fault("infrastructure", "connection", f"the connection to {where} failed{after} "
                     f"({_first_line(errors[-1])}): check the server and the network")
    if "LMServerError" in names or (status is not None and status >= 500):
        return fault("infrastructure", "server_error", f"{where} answered {status or 'a server error'}{after}: the "
                     "provider is failing; resume later with the same command")
    if "LMInvalidRequestError" in names or status == 400:
        return fault("infrastructure", "invalid_request", f"{where} rejected the request of {who} (400): "
                     f"{_first_line(exc)}")
    return fault("infrastructure", "harness_error", f"the evaluation failed outside the model's reply: {_first_line(exc)}")


def _most_frequent_first(counts: Mapping[str, int]) -> dict[str, int]:
    return dict(sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])))


def count_reasons(reasons: Iterable[str]) -> dict[str, int]:
    """How often each reason occurs, most frequent first (ties by name)."""
    return _most_frequent_first(Counter(reasons))


def describe_counts(counts: dict[str, int]) -> str:
    """`timeout 2, server_error 1`: fault reasons by count, most frequent first."""
    return ", ".join(f"{reason} {n}" for reason, n in _most_frequent_first(counts).items())
