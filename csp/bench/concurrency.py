"""`python -m csp.bench concurrency`: wall time against the ideal with many instances in flight, for each
provider protocol, and what each instance pays before its first request reaches the provider.

A loopback server per protocol (OpenAI chat completions for `model=gpt4o`, Anthropic Messages for
`model=claude`), each in its own process, answers like the offline oracle after a fixed delay, so
every instance is solved. `method=csp` runs over the first N gridworld instances at each concurrency.
The server stamps when each request arrives and is answered and which instance it is about; the run
stamps when each instance's evaluation begins. Both clocks are `time.perf_counter` (CLOCK_MONOTONIC,
shared by the processes of one machine).

By default every cell runs in a fresh interpreter, so each pays the cold start a real run pays
(LiteLLM's lazy imports at its first completion, the sandbox's first start); `--same-process` runs
them all here, when only the first cell pays it.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

from csp.testing.fake_anthropic import FakeAnthropicServer
from csp.testing.fake_openai import FakeOpenAIServer, Reply, Responder

GOAL_RATIO = 1.25  # wall <= 1.25 x ideal at concurrency 8 and 16
GOAL_AT = (8, 16)


# -- the server side: stamps per request ------------------------------------------------------------

def _text(content: Any) -> str:
    if isinstance(content, list):
        return "".join(part.get("text", "") for part in content if isinstance(part, dict))
    return content or ""


class StampedOpenAI(FakeOpenAIServer):
    """The loopback server, recording (instance id, arrived, answered) per request.

    The instance is the one whose prompt the request's last user message holds (as the oracle reads
    a request that reaches it over the wire). Arrived: when the server has read the request;
    answered: when its reply is ready, after the scripted delay (writing it out adds well under 1 ms).
    """

    def __init__(self, responder: Responder, prompts: list[tuple[str, str]]):
        super().__init__(responder)
        self.prompts = prompts
        self.served: list[tuple[str | None, float, float]] = []

    def next_reply(self, body: dict[str, Any]) -> Reply:
        arrived = time.perf_counter()
        messages = body.get("messages", [])
        last = next((_text(m.get("content")) for m in reversed(messages) if m.get("role") == "user"), "")
        instance = next((iid for prompt, iid in self.prompts if prompt in last), None)
        reply = super().next_reply(body)
        with self._lock:
            self.served.append((instance, arrived, time.perf_counter() + reply.delay_s))
        return reply


class StampedAnthropic(StampedOpenAI, FakeAnthropicServer):
    """The stamped server with Anthropic's paths and reply shapes."""


@dataclass(frozen=True)
class Protocol:
    """A provider protocol: the shipped model config speaking it, its key variable and its server."""

    name: str
    model: str
    key_env: str
    server: type[StampedOpenAI]


PROTOCOLS = {
    "openai": Protocol("openai", "gpt4o", "OPENAI_API_KEY", StampedOpenAI),
    "anthropic": Protocol("anthropic", "claude", "ANTHROPIC_API_KEY", StampedAnthropic),
}


def serve(protocol: str, task: str, delay_s: float, conn: Connection) -> None:
    """One protocol's loopback server in its own process, so its work never shares the run's interpreter.

    Commands on `conn`: "stats" (the requests since the last "stats", and the most in flight at once),
    "stop".
    """
    from csp.tasks.base import get_task
    from csp.tasks.store import load_instances
    from csp.testing.fake_openai import oracle_responder

    instances = load_instances(task)
    prompts = [(get_task(task).prompt(inst), inst.id) for inst in instances]
    server = PROTOCOLS[protocol].server(oracle_responder(task, instances, delay_s=delay_s), prompts)
    with server:
        conn.send(server.base_url)
        while conn.recv() != "stop":
            with server._lock:
                served = list(server.served)
                server.served.clear()
                server.requests.clear()
                peak, server.max_in_flight = server.max_in_flight, 0
            conn.send({"served": served, "max_in_flight": peak})


class Servers:
    """The loopback server of each protocol, each in a process of its own."""

    def __init__(self, protocols: list[str], task: str, delay_s: float):
        context = multiprocessing.get_context("spawn")  # safe whatever threads this process has
        self.links: dict[str, tuple[Connection, Any]] = {}
        self.urls: dict[str, str] = {}
        for name in protocols:
            ours, theirs = context.Pipe()
            process = context.Process(target=serve, args=(name, task, delay_s, theirs), daemon=True)
            process.start()
            self.links[name] = (ours, process)
        for name, (conn, process) in self.links.items():
            deadline = time.monotonic() + 120
            while not conn.poll(0.5):  # a server that died (or never started) must not hang the benchmark
                if not process.is_alive() or time.monotonic() > deadline:
                    self.close()
                    raise RuntimeError(f"the {name} loopback server did not start (exit code {process.exitcode})")
            self.urls[name] = conn.recv()

    def stats(self, name: str) -> dict[str, Any]:
        conn, _ = self.links[name]
        conn.send("stats")
        stats: dict[str, Any] = conn.recv()
        return stats

    def close(self) -> None:
        for conn, process in self.links.values():
            if process.is_alive():
                conn.send("stop")
                process.join(timeout=10)
            if process.is_alive():
                process.terminate()


# -- the run side: stamps per instance --------------------------------------------------------------

def cell_overrides(protocol: Protocol, task: str, base_url: str, concurrency: int, instances: int) -> list[str]:
    return [f"+task={task}", f"model={protocol.model}", f"model.api_base={base_url}", "model.cache=false",
            "runner.progress=false", f"runner.concurrency={concurrency}", f"n={instances}"]


def run_cell(protocol_name: str, task: str, base_url: str, concurrency: int, instances: int) -> dict[str, Any]:
    """One run in this process: its wall time, when each instance began, each record's outcome and timing."""
    from csp.run.evaluation import Evaluation
    from csp.run.results import ResultRecord
    from csp.tasks.base import Instance
    from csp.testing.settings import settings_for

    protocol = PROTOCOLS[protocol_name]
    os.environ.setdefault(protocol.key_env, "dummy-key-for-the-loopback-server")

    class Stamped(Evaluation):
        began: dict[str, float]

        def evaluate(self, instance: Instance) -> Any:
            self.began[instance.id] = time.perf_counter()
            return super().evaluate(instance)

    with tempfile.TemporaryDirectory() as out:
        made = time.perf_counter()
        run = Stamped(settings_for(*cell_overrides(protocol, task, base_url, concurrency, instances)), Path(out),
                      echo=lambda _: None)
        run.began = {}
        start = time.perf_counter()
        records: list[ResultRecord] = run.run()
        wall = time.perf_counter() - start
    return {"wall_s": wall, "setup_s": start - made, "began": run.began,
            "records": [{"id": r.instance_id, "ok": r.success_strict, "error": r.error, "calls": r.lm_calls,
                         "timing": r.timing} for r in records]}


def run_fresh(protocol: str, task: str, base_url: str, concurrency: int, instances: int) -> dict[str, Any]:
    """One run in a fresh interpreter (`--cell`), which pays a real run's cold start."""
    argv = [sys.executable, "-m", "csp.bench", "concurrency", "--cell", protocol, "--base-url", base_url,
            "--task", task, "--concurrency", str(concurrency), "--instances", str(instances)]
    done = subprocess.run(argv, capture_output=True, text=True, check=False)
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    if done.returncode != 0 or not lines:
        raise RuntimeError(f"the {protocol} cell at concurrency {concurrency} failed:\n{done.stderr[-4000:]}")
    result: dict[str, Any] = json.loads(lines[-1])
    return result


# -- the figures --------------------------------------------------------------------------------------

@dataclass
class Row:
    """One (protocol, concurrency) cell's figures; seconds throughout."""

    protocol: str
    concurrency: int
    instances: int
    solved: int
    failed: list[str]
    wall_s: float
    ideal_s: float
    ratio: float             # wall / ideal
    bound_s: float           # a lower bound on the wall time (see BOUND)
    server_s: float          # total server time: arrival to reply ready, over every request
    sandbox_s: float         # total sandbox time (records' timing.sandbox_s)
    requests: int
    max_in_flight: int
    startup_first: list[float] = field(default_factory=list)  # start to first request, the first wave
    startup_later: list[float] = field(default_factory=list)
    overhead_first: list[float] = field(default_factory=list)  # lm_s minus the instance's server time
    overhead_later: list[float] = field(default_factory=list)
    setup_s: float = 0.0     # building the run (settings, LMs, loading LiteLLM) before its first instance
    load: tuple[float, float] = (0.0, 0.0)  # load average before and after


def figures(protocol: str, concurrency: int, run: dict[str, Any], server: dict[str, Any],
            cores: int, load: tuple[float, float]) -> Row:
    """Join the run's stamps and the server's: the ideal, and each instance's start-up cost."""
    records = run["records"]
    served = [(iid, arrived, answered) for iid, arrived, answered in server["served"]]
    server_s = sum(answered - arrived for _, arrived, answered in served)
    sandbox_s = sum(r["timing"].get("sandbox_s", 0.0) for r in records)
    ideal = server_s / concurrency + sandbox_s / min(concurrency, cores)
    bound = max((server_s + sandbox_s) / concurrency, sandbox_s / min(concurrency, cores))
    first_arrival: dict[str, float] = {}
    own_server_s: dict[str, float] = {}
    for iid, arrived, answered in served:
        if iid is None:
            continue
        first_arrival[iid] = min(arrived, first_arrival.get(iid, arrived))
        own_server_s[iid] = own_server_s.get(iid, 0.0) + answered - arrived
    began: dict[str, float] = run["began"]
    first_wave = set(sorted(began, key=began.__getitem__)[:concurrency])
    row = Row(protocol=protocol, concurrency=concurrency, instances=len(records),
              solved=sum(1 for r in records if r["ok"]), failed=[r["id"] for r in records if not r["ok"]],
              wall_s=run["wall_s"], ideal_s=ideal, ratio=run["wall_s"] / ideal if ideal > 0 else float("nan"),
              bound_s=bound, server_s=server_s, sandbox_s=sandbox_s, requests=len(served),
              max_in_flight=server["max_in_flight"], setup_s=run["setup_s"], load=load)
    for r in records:
        iid = r["id"]
        wave = iid in first_wave
        if iid in first_arrival and iid in began:
            (row.startup_first if wave else row.startup_later).append(first_arrival[iid] - began[iid])
        overhead = r["timing"].get("lm_s", 0.0) - own_server_s.get(iid, 0.0)
        (row.overhead_first if wave else row.overhead_later).append(overhead)
    return row


def _mean_max(values: list[float]) -> str:
    return f"{statistics.mean(values):.3f}/{max(values):.3f}" if values else "-"


def _mean(values: list[float]) -> str:
    return f"{statistics.mean(values):.3f}" if values else "-"


HEADERS = ("protocol", "conc", "solved", "wall s", "ideal s", "wall/ideal", "bound s", "wall/bound",
           "max in-flight", "start-up 1st wave mean/max s", "start-up later mean/max s", "LM overhead 1st/later s", "load")


def row_cells(row: Row) -> list[str]:
    return [row.protocol, str(row.concurrency), f"{row.solved}/{row.instances}", f"{row.wall_s:.2f}",
            f"{row.ideal_s:.2f}", f"{row.ratio:.2f}", f"{row.bound_s:.2f}",
            f"{row.wall_s / row.bound_s:.2f}" if row.bound_s > 0 else "-", str(row.max_in_flight),
            _mean_max(row.startup_first), _mean_max(row.startup_later), f"{_mean(row.overhead_first)}/{_mean(row.overhead_later)}",
            f"{row.load[0]:.1f}-{row.load[1]:.1f}"]


def print_table(rows: list[Row], echo: Callable[[str], None] = print) -> None:
    table = [list(HEADERS), *(row_cells(r) for r in rows)]
    widths = [max(len(line[i]) for line in table) for i in range(len(HEADERS))]
    for line in table:
        echo(" | ".join(cell.rjust(width) for cell, width in zip(line, widths, strict=True)))


def verdict(rows: list[Row]) -> str:
    judged = [r for r in rows if r.concurrency in GOAL_AT]
    if not judged:
        return f"goal: wall <= {GOAL_RATIO} x ideal at concurrency {' and '.join(map(str, GOAL_AT))} (none run)"
    met = all(r.ratio <= GOAL_RATIO for r in judged)
    return (f"goal: wall <= {GOAL_RATIO} x ideal at concurrency {' and '.join(map(str, GOAL_AT))}: "
            + ("met" if met else "MISSED") + " ("
            + ", ".join(f"{r.protocol}@{r.concurrency} {r.ratio:.2f}" for r in judged) + ")")


def benchmark(protocols: list[str], concurrencies: list[int], instances: int, delay_s: float, task: str,
              fresh: bool, echo: Callable[[str], None] = print) -> list[Row]:
    """Every (protocol, concurrency) cell, one row each, printed as a table; the rows are returned."""
    from csp.tasks.store import load_instances

    available = len(load_instances(task))
    if instances > available:
        raise SystemExit(f"{task} has {available} instances in its default split; ask for at most that many")
    cores = os.cpu_count() or 1
    echo(f"concurrency: {task}, method=csp, the first {instances} of its {available} instances (default split), "
         f"replies after {delay_s * 1000:.0f} ms; {'a fresh interpreter per cell' if fresh else 'one interpreter'}; "
         f"{cores} cores; load average {os.getloadavg()[0]:.1f} at the start")
    echo(f"ideal = total server time / concurrency + total sandbox time / min(concurrency, {cores} cores); "
         "server time: each request's arrival to its reply ready (after the delay); sandbox time: the records' "
         "timing.sandbox_s")
    echo("bound = max((server + sandbox) / concurrency, sandbox / min(concurrency, cores)): a lower bound, since "
         "one instance's programs run while others wait on the server, which the ideal's sum does not count")
    echo("start-up: an instance's start (its evaluation begins) to its first request reaching the server; "
         "first wave = the first `concurrency` instances started. LM overhead: an instance's timing.lm_s minus "
         "its requests' server time, mean per instance")
    servers = Servers(protocols, task, delay_s)
    rows: list[Row] = []
    try:
        for protocol in protocols:
            for concurrency in concurrencies:
                servers.stats(protocol)  # forget anything earlier
                before = os.getloadavg()[0]
                run = (run_fresh if fresh else run_cell)(protocol, task, servers.urls[protocol], concurrency,
                                                          instances)
                rows.append(figures(protocol, concurrency, run, servers.stats(protocol), cores,
                                    (before, os.getloadavg()[0])))
    finally:
        servers.close()
    echo("")
    print_table(rows, echo)
    echo("")
    for row in rows:
        failed = f"; not solved: {', '.join(row.failed)}" if row.failed else ""
        echo(f"{row.protocol}@{row.concurrency}: {row.requests} requests, server {row.server_s:.2f} s, sandbox "
             f"{row.sandbox_s:.2f} s in total; run built in {row.setup_s:.2f} s before its first instance{failed}")
    echo(verdict(rows))
    return rows


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.bench concurrency", description=__doc__.split("\n\n")[0])
    parser.add_argument("--instances", type=int, default=64, help="gridworld instances per cell (default 64)")
    parser.add_argument("--concurrency", type=int, nargs="+", default=[1, 8, 16], help="default: 1 8 16")
    parser.add_argument("--protocols", nargs="+", choices=sorted(PROTOCOLS), default=["openai", "anthropic"])
    parser.add_argument("--delay-ms", type=float, default=200.0, help="server time per reply (default 200)")
    parser.add_argument("--task", default="gridworld")
    parser.add_argument("--same-process", action="store_true",
                        help="run every cell in this interpreter (only the first pays the cold start)")
    parser.add_argument("--json", type=Path, default=None, help="also write the rows here")
    parser.add_argument("--cell", choices=sorted(PROTOCOLS), help=argparse.SUPPRESS)  # one fresh cell
    parser.add_argument("--base-url", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.cell:
        print(json.dumps(run_cell(args.cell, args.task, args.base_url, args.concurrency[0], args.instances)))
        return 0
    rows = benchmark(args.protocols, args.concurrency, args.instances, args.delay_ms / 1000, args.task,
                     fresh=not args.same_process)
    if args.json:
        args.json.write_text(json.dumps([asdict(r) for r in rows], indent=1))
    return 0 if all(r.solved == r.instances for r in rows) else 1
