"""Helpers for the optimisation tests: a loopback model that plans like the oracle and proposes like a
prompt writer, an outage that can be switched on and off, and optimisation settings for a tiny run."""

from __future__ import annotations

import functools
import json
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from csp.optimize.job import Outcome, optimise, prepare
from csp.optimize.settings import compose
from csp.oracle.registry import OracleError
from csp.oracle.wire import output_fields
from csp.tasks.base import Instance
from csp.tasks.store import load_instances
from csp.testing.fake_openai import Reply, oracle_responder

PROMPT, COMPLETION = 120, 40
PROPOSAL = "Plan it step by step with a breadth-first search over the grid."
WRONG_PROGRAM = "[[ ## reasoning ## ]]\nA guess.\n\n[[ ## program ## ]]\n```python\nprint('<<<[]>>>')\n```\n\n" \
                "[[ ## completed ## ]]"


@functools.cache
def instances(task: str = "gridworld") -> list[Instance]:
    """The train and dev instances a tiny optimisation uses (the loopback oracle must know them); generated
    from their seeds on each load, so loaded once."""
    return load_instances(task, "train") + load_instances(task, "dev")


def _system(body: dict[str, Any]) -> str:
    texts = [str(body.get("system") or "")] if body.get("system") and isinstance(body.get("system"), str) else []
    if isinstance(body.get("system"), list):
        texts += [str(part.get("text", "")) for part in body["system"] if isinstance(part, dict)]
    for message in body.get("messages", []):
        if message.get("role") == "system":
            content = message.get("content")
            texts.append(content if isinstance(content, str) else
                         "".join(p.get("text", "") for p in content or [] if isinstance(p, dict)))
    return "\n".join(texts)


def _text(content: Any) -> str:
    return content if isinstance(content, str) else "".join(p.get("text", "") for p in content or []
                                                             if isinstance(p, dict))


def _users(body: dict[str, Any]) -> str:
    """Every user turn of a request, in order."""
    return "\n".join(_text(m.get("content")) for m in body.get("messages", []) if m.get("role") == "user")


def is_proposal(body: dict[str, Any]) -> bool:
    """A request of MIPRO's proposer or GEPA's reflection: no planning signature asks it."""
    return "`program`" not in _system(body) and "`check_program`" not in _system(body) \
        and "`decision`" not in _system(body)


@dataclass
class Model:
    """A loopback model: planning roles answered like the oracle, every other request (MIPRO's proposer,
    GEPA's reflection) with one fixed instruction; `hard` instances are answered wrongly by TaskLLM until
    its instructions carry that proposal (so GEPA has something to learn); `down` makes it fail."""

    task: str = "gridworld"
    hard: set[str] = field(default_factory=set)
    cache_read: int = 0  # prompt-cache tokens each reply reports (priced at the provider's cache rates)
    cache_write: int = 0
    down: Reply | None = None
    down_after: int | None = None  # fail every request after this many answered ones
    answered: int = 0
    failed: int = 0
    proposals: int = 0
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def __post_init__(self) -> None:
        self.oracle = _oracle(self.task, tuple(self.usage().items()))
        self.prompts = _prompts(self.task)

    def usage(self) -> dict[str, int]:
        return {"prompt_tokens": PROMPT, "completion_tokens": COMPLETION, "cache_read_tokens": self.cache_read,
                "cache_write_tokens": self.cache_write}

    def reply(self, extra: dict[str, Any]) -> Reply:
        return Reply(**self.usage(), **extra)

    def __call__(self, body: dict[str, Any]) -> Reply:
        with self._lock:
            if self.down is not None and (self.down_after is None or self.answered >= self.down_after):
                self.failed += 1
                return self.down
            self.answered += 1
        system = _system(body)
        if is_proposal(body):
            with self._lock:
                self.proposals += 1
            return self.reply({"content": _proposal(system)})
        if "`program`" in system and PROPOSAL not in system:
            user = _users(body)  # a conversation asks its question in the first turn only
            if any(self.prompts[i] in user for i in self.hard):
                return self.reply({"content": WRONG_PROGRAM})
        try:
            return self.oracle(body)
        except OracleError as exc:  # a request this model cannot answer is a test's mistake: say so
            raise AssertionError(f"the loopback oracle cannot answer: {exc}") from None


@functools.cache
def _oracle(task: str, usage: tuple[tuple[str, int], ...]) -> Callable[[dict[str, Any]], Reply]:
    return oracle_responder(task, instances(task), **dict(usage))


@functools.cache
def _prompts(task: str) -> dict[str, str]:
    from csp.tasks.base import get_task

    return {inst.id: get_task(task).prompt(inst) for inst in instances(task)}


def _proposal(system: str) -> str:
    """The fixed proposal in the format the request's adapter reads: JSON (GEPA's proposer) or chat fields."""
    fields = output_fields(system)
    if "JSON" in system:
        return json.dumps(dict.fromkeys(fields, PROPOSAL))
    return "".join(f"[[ ## {name} ## ]]\n{PROPOSAL}\n\n" for name in fields) + "[[ ## completed ## ]]"


# Small budgets: every optimiser finishes in seconds and still takes each of its phases.
OPTIMIZER_OVERRIDES = {
    "bootstrap": ["optimizer=bootstrap", "optimizer.max_bootstrapped_demos=1"],
    "mipro": ["optimizer=mipro", "optimizer.auto=null", "+optimizer.num_candidates=3",
              "+optimizer.compile.num_trials=2", "optimizer.max_bootstrapped_demos=1",
              "+optimizer.compile.data_aware_proposer=false", "+optimizer.compile.program_aware_proposer=false"],
    "gepa": ["optimizer=gepa", "optimizer.auto=null", "+optimizer.max_metric_calls=40", "method.max_rounds=1"],
}


def overrides(optimizer: str, config: str, base_url: str, *extra: str) -> list[str]:
    """A tiny optimisation of gridworld's tier 1 with a shipped model config pointed at the loopback server."""
    return ["+task=gridworld", f"model={config}", f"model.api_base={base_url}", "tiers=[1]", "train_per_tier=1",
            "dev_per_tier=1", "runner.concurrency=1", "model.num_retries=0", *OPTIMIZER_OVERRIDES[optimizer], *extra]


def run(out: Path, *args: str, echo: Callable[[str], None] | None = None) -> Outcome:
    """One optimisation in this process, as `python -m csp.optimize` runs it (without its exit code)."""
    say = echo or (lambda _line: None)
    return optimise(prepare(compose(*args), out, echo=say), echo=say)


def report(out: Path) -> dict[str, Any]:
    return json.loads((out / "optimize.json").read_text())
