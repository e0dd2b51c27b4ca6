"""`python -m csp.bench cache_share`: the share of the CSP loop's input tokens a provider's prompt cache would serve,
per task and protocol, read from the requests as they reach a loopback server.

Each task's first instance of its lowest and of its highest tier runs through `method=csp` with `model=claude`
(Anthropic Messages) and `model=gpt4o` (OpenAI chat) against the scripted servers, which answer as the oracle but
always steer to `continue`, so every instance makes all its rounds, in the layout `--history` names (the CSP
loop's `method.history`). The requests are replayed through a cache holding every earlier request's prefixes
(csp.lm.cache_replay). The oracle writes short programs and replies, where a model's are longer: under `latest`
later rounds then carry more text that changes, so the figures are an upper side; under `append` a model's
replies add text each round that is new, but also lengthen the earlier rounds that later ones find cached.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from collections import defaultdict
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel, Field

from csp.lm.cache_replay import MIN_CACHEABLE_TOKENS, CacheShare, Protocol, cache_share, replay
from csp.testing.fake_anthropic import FakeAnthropicServer
from csp.testing.fake_openai import FakeOpenAIServer, oracle_responder
from csp.testing.multiround import always_continue

if TYPE_CHECKING:
    from csp.run.settings import RunSettings

GOAL_LATER_SHARE = 0.5  # at least half of the input tokens of rounds 2 and later
CONFIG_OF: dict[Protocol, str] = {"anthropic": "claude", "openai": "gpt4o"}
KEY_ENV = "CSP_BENCH_CACHE_KEY"  # a made-up key for the loopback servers, set in this process only


class TaskShare(BaseModel):
    """One task's figures on one protocol."""

    task: str
    protocol: Protocol
    instances: list[str]
    share: CacheShare = Field(description="prefixes cached from the provider's minimum length on")
    stable: CacheShare = Field(description="every stable prefix cached whatever its length: what the ordering allows")
    usd: float | None = Field(default=None, description="the input tokens' price without a prompt cache")
    usd_cached: float | None = Field(default=None, description="their price with one: reads and writes at the "
                                     "model's cache prices")


def picked_ids(task: str) -> list[str]:
    """The first instance of the lowest and of the highest tier."""
    from csp.tasks.store import load_instances

    instances = load_instances(task)
    tiers = sorted({i.tier for i in instances})
    return list(dict.fromkeys(next(i.id for i in instances if i.tier == t) for t in (tiers[0], tiers[-1])))


def measure(task: str, protocol: Protocol, ids: list[str], out: Path, max_rounds: int = 3,
            history: str = "append", replies: str = "oracle") -> TaskShare:
    """Run the CSP loop on `ids` and replay its requests: against the protocol's loopback server (`oracle`),
    or against the bill's stand-in model, whose replies have the lengths the estimate assumes (`assumed`)."""
    from csp.run.compose import compose_settings
    from csp.run.evaluation import Evaluation

    if replies == "assumed":
        settings = compose_settings(f"+task={task}", f"model={CONFIG_OF[protocol]}", "method=csp",
                                    f"method.max_rounds={max_rounds}", f"method.history={history}")
        return _figures(task, protocol, ids, settings, _stand_in_bodies(settings, ids, protocol))
    server_class = FakeAnthropicServer if protocol == "anthropic" else FakeOpenAIServer
    os.environ.setdefault(KEY_ENV, "loopback-only")
    with server_class(always_continue(oracle_responder(task))) as server:
        settings = compose_settings(f"+task={task}", f"model={CONFIG_OF[protocol]}", f"model.api_base={server.base_url}",
                                    f"model.api_key_env={KEY_ENV}", "model.cache=false", "method=csp",
                                    f"method.max_rounds={max_rounds}", f"method.history={history}",
                                    f"ids=[{','.join(ids)}]",
                                    "runner.concurrency=1", "runner.progress=false")
        Evaluation(settings, out, echo=lambda _: None).run()
        bodies = list(server.requests)
    return _figures(task, protocol, ids, settings, bodies)


def _stand_in_bodies(settings: RunSettings, ids: list[str], protocol: Protocol) -> list[dict[str, Any]]:
    """The request bodies the loop sends on `ids` when every reply has the estimate's assumed length (700/400/150
    tokens for TaskLLM/CheckLLM/SteerLLM; SteerLLM always continuing), a role's calls together, in order."""
    from csp.lm.cache_replay import bodies_of
    from csp.run.bill import Assumptions, _dry_run
    from csp.tasks.base import get_task
    from csp.tasks.store import load_instances

    task = get_task(settings.task.name)
    by_id = {i.id: i for i in load_instances(settings.task.name)}
    by_role: dict[str, list[list[dict[str, Any]]]] = defaultdict(list)
    for instance in (by_id[i] for i in ids):
        sent, _rounds = _dry_run(settings, Assumptions(), task.prompt(instance), instance)
        for call in sent:
            by_role[call.role].append([dict(m) for m in call.messages])
    return [body for requests in by_role.values() for body in bodies_of(requests, protocol)]


def _figures(task: str, protocol: Protocol, ids: list[str], settings: RunSettings, bodies: list[dict[str, Any]]) -> TaskShare:
    """The replayed shares of one task's requests, and their input priced without and with the cache."""
    from csp.lm import offline_litellm
    from csp.run.bill import RoleBill, _cached_price

    litellm = offline_litellm()
    model = settings.model.name

    def count(text: str) -> int:
        return int(litellm.token_counter(model=model, text=text)) if text else 0

    calls = replay(bodies, protocol, count)
    priced = RoleBill(role="all", model=model, tokens_in=sum(c.input_tokens for c in calls),
                      cached_tokens=sum(c.cached_tokens for c in calls),
                      written_tokens=sum(c.written_tokens for c in calls) if protocol == "anthropic" else 0)
    return TaskShare(task=task, protocol=protocol, instances=ids, share=cache_share(calls),
                     stable=cache_share(replay(bodies, protocol, count, min_tokens=1)),
                     usd=_cached_price(settings.model, priced.model_copy(update={"cached_tokens": 0, "written_tokens": 0})),
                     usd_cached=_cached_price(settings.model, priced))


HEADER = ("| task | protocol | instances | calls | input tokens | cacheable | rounds 2+ input | rounds 2+ cacheable "
          "| goal | rounds 2+ stable, any length | input $ without / with cache |\n"
          "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: |")


def row(r: TaskShare) -> str:
    """One task's figures as a Markdown table row."""
    s = r.share
    goal = "met" if s.later_share >= GOAL_LATER_SHARE else "not met"
    return (f"| {r.task} | {r.protocol} | {' '.join(r.instances)} | {s.calls} | {s.input_tokens} | {s.share:.0%} | "
            f"{s.later_input_tokens} | {s.later_share:.0%} | {goal} | {r.stable.later_share:.0%} | "
            f"{_usd(r.usd)} / {_usd(r.usd_cached)} |")


def _usd(value: float | None) -> str:
    return "unpriced" if value is None else f"${value:.4f}"


def main(argv: list[str] | None = None) -> int:
    from csp.tasks.base import ClosedLoopTask, get_task, task_names

    parser = argparse.ArgumentParser(prog="python -m csp.bench cache_share", description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="+", default=None, help="tasks to measure (default: every task)")
    parser.add_argument("--protocols", nargs="+", choices=list(CONFIG_OF), default=list(CONFIG_OF))
    parser.add_argument("--rounds", type=int, default=3, help="the CSP loop's max_rounds (default 3)")
    parser.add_argument("--history", choices=["append", "latest"], default="append",
                        help="the CSP loop's method.history: one conversation per role (default) or standalone requests")
    parser.add_argument("--replies", choices=["oracle", "assumed"], default="oracle",
                        help="the oracle's short replies at the loopback servers (default), or replies of the lengths "
                             "runner.estimate assumes (700/400/150 tokens), from its stand-in model")
    args = parser.parse_args(argv)
    tasks = args.tasks or task_names()
    unknown = sorted(set(tasks) - set(task_names()))
    if unknown:
        print(f"error: unknown task {unknown[0]!r}; known: {', '.join(task_names())}", file=sys.stderr)
        return 2
    print(f"method.history={args.history}, {args.rounds} rounds, {args.replies} replies. Prefixes cached from {MIN_CACHEABLE_TOKENS} tokens on; "
          f"goal: at least {GOAL_LATER_SHARE:.0%} of the input tokens of rounds 2 and later.")
    print(HEADER, flush=True)
    with tempfile.TemporaryDirectory(prefix="csp-cache-share-") as tmp:
        for task in tasks:
            if isinstance(get_task(task), ClosedLoopTask) and args.replies == "oracle":
                # A trial's requests speak of the scene as it is now, which the loopback oracle cannot read back;
                # the stand-in answers any scene, and its figures are those of the first plan (as the estimate's).
                print(f"| {task} | (closed loop: not measured) |", flush=True)
                continue
            ids = picked_ids(task)
            for protocol in args.protocols:
                print(f"{task} on {protocol}: {' '.join(ids)} ...", file=sys.stderr, flush=True)
                folder = Path(tmp) / f"{task}-{protocol}"
                print(row(measure(task, protocol, ids, folder, args.rounds, args.history, args.replies)), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
