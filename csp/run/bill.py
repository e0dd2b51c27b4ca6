"""The bill before a run (`runner.estimate=true`): every prompt the method would send, built without calling a
model, its tokens counted with LiteLLM's counter for the role's model, priced with and without prompt caching.

The method runs once, on the run's first instance, against a stand-in model that answers every role with a
reply of the assumed length (SteerLLM always continuing, so every round is made); its programs run in the
sandbox as in a real run. Each of those requests is then rebuilt for every selected instance, with that
instance's question in place of the first's, and counted. The reply lengths and rounds are stated
assumptions, or the figures of an earlier run folder (`runner.estimate_from=FOLDER`). A closed-loop task's
trial plans again after each step; its estimate counts the calls of one plan per instance.
"""

from __future__ import annotations

import json
import re
import statistics
from collections import defaultdict
from pathlib import Path
from typing import Any

import dspy
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.lm15 import Message, Response, TextPart, Usage
from pydantic import BaseModel, Field

from csp.errors import UsageError
from csp.lm import ROLES, ModelConfig, model_facts, offline_litellm, provider_of, token_price, wire_name
from csp.lm.cache import marks_breakpoints
from csp.lm.cache_replay import Protocol, bodies_of, replay
from csp.methods import build_method, role_of
from csp.oracle.wire import output_fields
from csp.run.results import RESULTS_FILE, ResultsFile
from csp.run.selection import select
from csp.run.settings import RunSettings
from csp.tasks.base import ConfigurableTask, get_task
from csp.tasks.store import load_instances
from csp.variants import view_of

# Fields whose replies are programs: the stand-in writes a program that runs and prints an answer-shaped line.
_PROGRAM_FIELDS = ("program", "check_program", "code")


class ReplyLengths(BaseModel):
    """Output tokens of one reply, per role."""

    task: int = Field(default=700, ge=1, description="TaskLLM: reasoning and a program")
    check: int = Field(default=400, ge=1, description="CheckLLM: a checking program")
    steer: int = Field(default=150, ge=1, description="SteerLLM: a decision and guidance")

    def of(self, role: str) -> int:
        return int(getattr(self, role))


class Assumptions(BaseModel):
    """What the estimate assumes of the replies no model has written yet."""

    rounds: int | None = Field(default=None, description="rounds every instance makes (None: the method's maximum)")
    replies: ReplyLengths = ReplyLengths()
    source: str = "stated assumptions"

    def describe(self, rounds: int | None, steered: bool) -> str:
        made = f"{rounds} round{'s' if rounds != 1 else ''}" if rounds else "one call per predictor"
        steering = " (SteerLLM always continues)" if steered else ""
        lengths = f"replies of {self.replies.task}/{self.replies.check}/{self.replies.steer} tokens (task/check/steer)"
        return f"every instance makes {made}{steering}, {lengths} ({self.source})"


class RoleBill(BaseModel):
    """One role's share of a run's bill."""

    role: str
    model: str
    calls: int = 0
    tokens_in: int = 0
    tokens_out: int = 0
    cached_tokens: int = Field(default=0, description="input tokens a prompt cache would serve")
    written_tokens: int = Field(default=0, description="input tokens written to a prompt cache")
    usd: float | None = 0.0
    usd_cached: float | None = 0.0


class Bill(BaseModel):
    """The estimate of one run (one cell of a grid)."""

    label: str
    instances: int
    rounds: int | None
    assumptions: str
    roles: list[RoleBill]
    unavailable: str | None = Field(default=None, description="why no estimate could be made (the stand-in's "
                                    "replies did not satisfy the method)")

    @property
    def calls(self) -> int:
        return sum(r.calls for r in self.roles)

    @property
    def tokens_in(self) -> int:
        return sum(r.tokens_in for r in self.roles)

    @property
    def tokens_out(self) -> int:
        return sum(r.tokens_out for r in self.roles)

    @property
    def usd(self) -> float | None:
        return _total([r.usd for r in self.roles])

    @property
    def usd_cached(self) -> float | None:
        return _total([r.usd_cached for r in self.roles])

    def lines(self) -> list[str]:
        """The estimate as printed: the cell, each role, and the assumptions."""
        if self.unavailable:
            return [f"estimate: {self.label}: not available: {self.unavailable}"]
        out = [f"estimate: {self.label}: {self.instances} instances, {self.calls} calls, {self.tokens_in:,} input and "
               f"{self.tokens_out:,} output tokens, {_usd(self.usd)} without prompt caching, "
               f"{_usd(self.usd_cached)} with it"]
        for r in self.roles:
            out.append(f"  {r.role} ({r.model}): {r.calls} calls, {r.tokens_in:,} in ({r.cached_tokens:,} cacheable), "
                       f"{r.tokens_out:,} out: {_usd(r.usd)} / {_usd(r.usd_cached)} cached")
        out.append(f"  assuming {self.assumptions}; tokens counted with LiteLLM's counter for each role's model")
        return out


def _total(values: list[float | None]) -> float | None:
    return None if any(v is None for v in values) else sum(v or 0.0 for v in values)


def _usd(value: float | None) -> str:
    return "unpriced" if value is None else f"${value:,.2f}"


def total_lines(bills: list[Bill]) -> list[str]:
    """The grid's total over its cells."""
    missing = [b for b in bills if b.unavailable]
    bills = [b for b in bills if not b.unavailable]
    apart = f" ({len(missing)} more without an estimate)" if missing else ""
    return [f"estimate total over {len(bills)} runs{apart}: {sum(b.calls for b in bills)} calls, "
            f"{sum(b.tokens_in for b in bills):,} input and {sum(b.tokens_out for b in bills):,} output tokens, "
            f"{_usd(_total([b.usd for b in bills]))} without prompt caching, "
            f"{_usd(_total([b.usd_cached for b in bills]))} with it"]


# -- the stand-in model ---------------------------------------------------------------------------------------

class _Sent(BaseModel):
    """One request the method made of the stand-in, as chat messages, and the reply it got."""

    role: str
    messages: list[dict[str, str]]
    reply: str


def _filler(tokens: int) -> str:
    return " ".join(["plan"] * max(tokens, 1))


# A field's type as the chat adapter's system prompt states it: "1. `next_tool_name` (Literal['python', 'finish'])".
_TYPED_FIELD = re.compile(r"^\s*\d+\.\s*`(\w+)`\s*\(([^)]*)\)", re.MULTILINE)
# Choices that end a method's loop early; the stand-in picks another, so every round or step is made.
_STOPPING = {"return", "terminate", "finish", "done", "stop"}


def _field_types(system: str) -> dict[str, str]:
    outputs = system[system.find("Your output fields are:"):]
    return dict(_TYPED_FIELD.findall(outputs))


def _value(name: str, kind: str, share: int) -> str:
    """A value of the field's type: a long enough text or program for strings, the smallest valid value else."""
    if kind.startswith("Literal"):
        options = re.findall(r"'([^']*)'", kind)
        going = [o for o in options if o not in _STOPPING]
        return "continue" if "continue" in options else (going or options or [""])[0]
    if kind.startswith("list[int"):
        return "[0]"
    if kind.startswith(("list", "dict", "int", "float", "bool")):
        return {"list": "[]", "dict": "{}", "int": "0", "float": "0.0", "bool": "False"}[re.split(r"\W", kind)[0]]
    if name in _PROGRAM_FIELDS:
        return "```python\n" + "# plan step\n" * max(share // 4, 1) + "print('<<<>>>')\n```"  # 4 tokens a line
    return _filler(share)


def stand_in_reply(system: str, tokens: int) -> str:
    """A reply in the chat adapter's fields, about `tokens` long: programs that run, choices that keep the loop going."""
    fields = output_fields(system)
    kinds = _field_types(system)
    free = [f for f in fields if kinds.get(f, "str") == "str"]
    share = max(tokens // max(len(free), 1), 1)
    parts = [f"[[ ## {name} ## ]]\n{_value(name, kinds.get(name, 'str'), share)}" for name in fields]
    return "\n\n".join([*parts, "[[ ## completed ## ]]"])


class StandInEngine:
    """A DSPy engine that records each request and answers with a reply of the role's assumed length."""

    def __init__(self, role: str, reply_tokens: int, sent: list[_Sent]):
        self.role, self.reply_tokens, self.sent = role, reply_tokens, sent

    def __deepcopy__(self, memo: dict[int, Any]) -> StandInEngine:
        return self

    def complete(self, request: Any) -> Response:
        system = request.system if isinstance(request.system, str) else "".join(p.text for p in request.system or [])
        messages = [{"role": "system", "content": system}] + [{"role": m.role, "content": m.text or ""}
                                                               for m in request.messages]
        reply = stand_in_reply(system, self.reply_tokens)
        self.sent.append(_Sent(role=self.role, messages=messages, reply=reply))
        return Response(id=None, model="estimate", message=Message.assistant([TextPart(reply)]), finish_reason="stop",
                        usage=Usage(input_tokens=0, output_tokens=0, total_tokens=0))

    def stream(self, request: Any) -> Any:
        raise NotImplementedError

    def close(self) -> None:
        pass


def _dry_run(settings: RunSettings, assumptions: Assumptions, question: str, instance: Any) -> tuple[list[_Sent], int | None]:
    """The requests the method makes on one instance against the stand-in, and the rounds it made."""
    task = get_task(settings.task.name)
    params = settings.method.params()
    params.pop("program", None)  # a compiled program's demos change prompts little; its file is not read here
    if assumptions.rounds is not None and "max_rounds" in params:
        params["max_rounds"] = assumptions.rounds
    program = build_method(params, task)
    sent: list[_Sent] = []
    lms = {role: dspy.LM(f"estimate/{role}", engine=StandInEngine(role, assumptions.replies.of(role), sent),
                         cache=False, num_retries=0) for role in ROLES}
    for name, predictor in program.named_predictors():
        predictor.lm = lms[role_of(program, name)]
    with dspy.context(lm=lms["task"], adapter=ChatAdapter()):
        result = program(question=question, problem=instance)
    return sent, int(getattr(result, "rounds", 0) or 0) or None


# -- pricing --------------------------------------------------------------------------------------------------

def _protocol(config: ModelConfig) -> Protocol | None:
    """How the role's provider caches prompts: by breakpoints, by itself, or not at all (None)."""
    _sent, provider = wire_name(config.name)
    if marks_breakpoints(provider):
        return "anthropic" if config.prompt_cache else None
    return "openai" if provider == "openai" else None


def _cached_price(config: ModelConfig, role: RoleBill) -> float | None:
    """Dollars with a prompt cache: cached input at the read price, written input at the write price."""
    if not provider_of(config).costs_money:
        return 0.0
    facts = model_facts(config)

    def price(name: str) -> float | None:
        own = getattr(config, name)
        value = own if own is not None else facts.get(name)
        return float(value) if value is not None else None

    p_in, p_out = price("input_cost_per_token"), price("output_cost_per_token")
    if p_in is None or p_out is None:
        return None
    p_read = price("cache_read_input_token_cost")
    p_write = price("cache_creation_input_token_cost")
    p_read = p_in if p_read is None else p_read
    p_write = p_in if p_write is None else p_write
    fresh = role.tokens_in - role.cached_tokens - role.written_tokens
    return fresh * p_in + role.cached_tokens * p_read + role.written_tokens * p_write + role.tokens_out * p_out


# -- the estimate ---------------------------------------------------------------------------------------------

def assumptions_from(folder: str | None) -> Assumptions:
    """The stated assumptions, or an earlier run folder's rounds and reply lengths."""
    if not folder:
        return Assumptions()
    path = Path(folder)
    records = [r for r in ResultsFile(path / RESULTS_FILE).read() if r.evaluated] if path.is_dir() else []
    if not records:
        raise UsageError(f"runner.estimate_from: no finished run in {folder} (no {RESULTS_FILE} with results)")
    rounds = max(round(statistics.mean(r.rounds for r in records)), 1)
    outputs: dict[str, list[int]] = defaultdict(list)
    for transcript in sorted((path / "transcripts").glob("*.json")):
        for call in json.loads(transcript.read_text()).get("calls", []):
            tokens = (call.get("usage") or {}).get("completion_tokens")
            if tokens:
                outputs[call["role"]].append(int(tokens))
    lengths = ReplyLengths(**{role: max(round(statistics.mean(v)), 1) for role, v in outputs.items() if role in ROLES})
    return Assumptions(rounds=rounds, replies=lengths, source=f"as in {folder}")


def estimate_run(settings: RunSettings, label: str) -> Bill:
    """The bill of the run the settings describe, no model called."""
    task = get_task(settings.task.name)
    if isinstance(task, ConfigurableTask) and settings.task.model_extra:
        task = task.configure(**settings.task.model_extra)
    instances = select(load_instances(settings.task.name, settings.split), n=settings.n, tiers=settings.tiers,
                       ids=settings.ids)
    assumptions = assumptions_from(settings.runner.estimate_from)
    roles: dict[str, ModelConfig] = {role: settings.roles.get(role, settings.model) for role in ROLES}
    def prompt(instance: Any) -> str:  # in the run's vocabulary (plain, or a variant's renaming)
        return view_of(task, instance, settings.variant).prompt(instance)

    first_question = prompt(instances[0])
    try:
        sent, rounds = _dry_run(settings, assumptions, first_question, instances[0])
    except Exception as exc:  # a method whose replies the stand-in cannot imitate: said, and the sweep goes on
        reason = f"{type(exc).__name__}: {(str(exc).strip().splitlines() or [''])[0][:200]}"
        return Bill(label=label, instances=len(instances), rounds=None, assumptions="", roles=[], unavailable=reason)
    litellm = offline_litellm()
    bills: dict[str, RoleBill] = {role: RoleBill(role=role, model=roles[role].name) for role in ROLES}
    bodies: dict[str, list[dict[str, Any]]] = defaultdict(list)
    out_tokens = [int(litellm.token_counter(model=roles[s.role].name, text=s.reply)) for s in sent]
    for instance in instances:
        question = prompt(instance)
        for call, tokens_out in zip(sent, out_tokens, strict=True):
            messages = [{**m, "content": m["content"].replace(first_question, question)} for m in call.messages]
            bill = bills[call.role]
            bill.calls += 1
            bill.tokens_in += int(litellm.token_counter(model=roles[call.role].name, messages=messages))
            bill.tokens_out += tokens_out
            bodies[call.role].append({"messages": messages})
    for role, bill in bills.items():
        config = roles[role]
        protocol = _protocol(config)
        if protocol is not None and bodies[role]:
            def count(text: str, model: str = config.name) -> int:
                return int(litellm.token_counter(model=model, text=text)) if text else 0

            calls = replay(bodies_of([b["messages"] for b in bodies[role]], protocol), protocol, count)
            bill.cached_tokens = sum(c.cached_tokens for c in calls)
            bill.written_tokens = sum(c.written_tokens for c in calls) if protocol == "anthropic" else 0
        bill.usd = token_price(config, bill.tokens_in, bill.tokens_out)
        bill.usd_cached = _cached_price(config, bill) if protocol is not None else bill.usd
    billed = [b for b in bills.values() if b.calls]
    return Bill(label=label, instances=len(instances), rounds=rounds, roles=billed,
                assumptions=assumptions.describe(rounds, steered=any(b.role == "steer" for b in billed)))
