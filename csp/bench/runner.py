"""`python -m csp.bench runner`: how close the runner keeps a slow provider busy, and its own overhead.

Part 1 runs `method=csp` over 140 instances against the loopback OpenAI-compatible server, every
call taking a fixed latency, and compares the wall time with the ideal `calls x latency /
concurrency`. The server answers like the oracle but with light programs (TaskLLM prints the
stored reference answer, CheckLLM prints `Correct`), so the figure measures the harness: LM calls,
two sandboxed programs per instance, validation and writing, interleaved across threads. The
sandbox's own throughput on this machine is measured too, since it bounds the run from below.

Part 2 runs the `oracle` model over all 140 instances of one task and prints the seconds per
instance spent outside the LM, by phase (from ResultRecord.timing). The oracle computes in the
harness and its two programs per round only print literals, so `sandbox` here is the sandbox's own
cost (gridworld on 2 loaded cores: 0.88 s per instance when the oracle's programs imported `csp` and
solved inside, 0.34 s once they print literals).
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from csp import sandbox
from csp.oracle.engine import Asked, OracleEngine
from csp.oracle.roles import fence, reference_answer
from csp.run.compose import compose_settings
from csp.testing.fake_openai import FakeOpenAIServer, Reply, Responder

PHASES = ("prompt_s", "lm_s", "sandbox_s", "validate_s", "write_s")


class LightOracle(OracleEngine):
    """Oracle answers whose programs print a stored answer, so the sandbox work per program is minimal."""

    programs = 0
    write_code = True  # False: answers in prose and no programs, to time the LM path alone

    def respond(self, asked: Asked) -> dict[str, Any]:
        fields = asked.call.signature.output_fields
        if not self.write_code and "program" in fields:
            return {"reasoning": "The stored plan.",
                    "program": f"The plan is {reference_answer(self.task, asked.instance)}"}
        if not self.write_code and "check_program" in fields:
            return {"check_program": "No checking program this time."}
        if "program" in fields or "check_program" in fields:
            with self._lock:
                self.programs += 1
        if "program" in fields:
            answer = reference_answer(self.task, asked.instance)
            return {"reasoning": "The stored plan.", "program": fence(f"print({answer!r})\n")}
        if "check_program" in fields:
            return {"check_program": fence("import sys\nsys.stdin.read()\nprint('Correct')\n")}
        return super().respond(asked)


def light_responder(task_name: str, latency_s: float, write_code: bool = True) -> tuple[Responder, LightOracle]:
    """Loopback replies from LightOracle, each after `latency_s` (and the engine, which counts programs)."""
    from dspy.lm15 import Message, Request

    from csp.tasks.base import get_task
    from csp.tasks.store import load_instances

    engine = LightOracle(get_task(task_name), load_instances(task_name))
    engine.write_code = write_code

    def text(message: dict[str, Any]) -> str:
        content = message.get("content")
        if isinstance(content, list):
            return "".join(p.get("text", "") for p in content if isinstance(p, dict))
        return content or ""

    def respond(body: dict[str, Any]) -> Reply:
        messages = body.get("messages", [])
        system = "\n".join(text(m) for m in messages if m.get("role") == "system")
        turns = tuple(Message.user(text(m)) if m["role"] == "user" else Message.assistant(text(m))
                      for m in messages if m.get("role") in {"user", "assistant"})
        response = engine.complete(Request(model="oracle", system=system, messages=turns))
        return Reply(content=response.message.text or "", delay_s=latency_s)

    return respond, engine


def sandbox_rate(programs: int, workers: int) -> float:
    """Trivial sandboxed programs per second with `workers` at once."""
    start = time.perf_counter()
    with ThreadPoolExecutor(workers) as pool:
        list(pool.map(lambda _: sandbox.run("print('<<<x>>>')", timeout_s=30), range(programs)))
    return programs / (time.perf_counter() - start)


def peak_rss_mib() -> tuple[float, float]:
    """Peak resident memory of this process and of its largest child, in MiB (Linux reports KiB)."""
    return (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
            resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024)


def serve(task: str, latency_s: float, write_code: bool, conn: Any) -> None:
    """The loopback server in its own process, so its work does not share the runner's interpreter."""
    responder, engine = light_responder(task, latency_s, write_code)
    with FakeOpenAIServer(responder) as server:
        conn.send(server.base_url)
        conn.recv()  # the benchmark is done
        conn.send((len(server.requests), engine.programs))


def throughput(task: str, latency_s: float, concurrency: int, sandbox_slots: int | None, write_code: bool) -> None:
    import multiprocessing

    from csp.run.evaluation import Evaluation

    if sandbox_slots:
        sandbox.set_concurrency(sandbox_slots)
    sandbox_workers = sandbox.concurrency()
    rate = sandbox_rate(4 * sandbox_workers, sandbox_workers) if write_code else float("inf")
    ours, theirs = multiprocessing.Pipe()
    server = multiprocessing.get_context("fork").Process(target=serve, args=(task, latency_s, write_code, theirs))
    server.start()
    try:
        base_url = ours.recv()
        with tempfile.TemporaryDirectory() as out:
            settings = compose_settings(
                f"+task={task}", "model=local", f"model.api_base={base_url}", "model.name=openai/test-model",
                "model.cache=false", "runner.progress=false", f"runner.concurrency={concurrency}",
                *([f"runner.sandbox_concurrency={sandbox_slots}"] if sandbox_slots else []))
            run = Evaluation(settings, Path(out), echo=lambda _: None)
            cpu0, start = time.process_time(), time.perf_counter()
            records = run.run()
            measured, cpu = time.perf_counter() - start, time.process_time() - cpu0
        ours.send("done")
        calls, programs = ours.recv()
    finally:
        server.join(timeout=10)
    ideal = calls * latency_s / concurrency
    sandbox_bound = programs / rate
    own, child = peak_rss_mib()
    mode = "light programs" if write_code else "no programs (LM path alone)"
    print(f"runner throughput ({mode}): {task}, method=csp, {len(records)} instances, concurrency {concurrency}, "
          f"{latency_s * 1000:.0f} ms per call; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"  solved {sum(r.success_strict for r in records)}/{len(records)}; model faults "
          f"{sum(1 for r in records if r.evaluated and r.error)}; not evaluated (infrastructure faults) "
          f"{sum(1 for r in records if not r.evaluated)}")
    print(f"  calls {calls}; ideal {ideal:.2f} s; measured {measured:.2f} s; ratio {measured / ideal:.2f} (goal <= 1.25)")
    print(f"  runner CPU {cpu:.2f} s ({cpu / max(calls, 1) * 1000:.1f} ms per call, one interpreter)")
    if programs:
        print(f"  sandbox: {programs} programs; alone it runs {rate:.1f}/s on {sandbox_workers} slots, so they need "
              f">= {sandbox_bound:.2f} s; ratio to max(ideal, sandbox bound) "
              f"{measured / max(ideal, sandbox_bound):.2f}")
    print(f"  peak resident memory: runner process {own:.0f} MiB (goal < 1536), largest child {child:.0f} MiB")


def overhead(task: str, concurrency: int) -> None:
    from csp.run.evaluation import Evaluation

    with tempfile.TemporaryDirectory() as out:
        settings = compose_settings(f"+task={task}", "model=oracle", "runner.progress=false",
                                    f"runner.concurrency={concurrency}")
        run = Evaluation(settings, Path(out), echo=lambda _: None)
        start = time.perf_counter()
        records = run.run()
        wall = time.perf_counter() - start
    print(f"oracle overhead: {task}, method=csp, {len(records)} instances, concurrency {concurrency}, "
          f"wall {wall:.1f} s; solved {sum(r.success_strict for r in records)}/{len(records)}; "
          f"sandbox {sandbox.isolation_label()}; load average {os.getloadavg()[0]:.1f}")
    print("  seconds per instance, mean (median): " + "; ".join(
        f"{phase[:-2]} {statistics.mean(r.timing.get(phase, 0.0) for r in records):.4f} "
        f"({statistics.median(r.timing.get(phase, 0.0) for r in records):.4f})" for phase in PHASES))
    other = [r.seconds - sum(r.timing.get(p, 0.0) for p in PHASES if p != "write_s") for r in records]
    print(f"  rest of the instance (method code, sandbox start-up and any wait for a sandbox slot): "
          f"{statistics.mean(other):.4f} s; whole instance {statistics.mean(r.seconds for r in records):.3f} s")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.bench runner", description=__doc__.split("\n\n")[0])
    parser.add_argument("--task", default="gridworld")
    parser.add_argument("--latency-ms", type=float, default=200.0)
    parser.add_argument("--concurrency", type=int, default=16)
    parser.add_argument("--sandbox-concurrency", type=int, default=None, help="sandbox slots (default: cores)")
    parser.add_argument("--no-programs", action="store_true", help="replies without code: the LM path alone")
    parser.add_argument("--skip", choices=["throughput", "overhead"], action="append", default=[])
    args = parser.parse_args(argv)
    if "throughput" not in args.skip:
        throughput(args.task, args.latency_ms / 1000, args.concurrency, args.sandbox_concurrency,
                   not args.no_programs)
    if "overhead" not in args.skip:
        overhead(args.task, sandbox.concurrency())  # one instance per sandbox slot: no queueing for slots
    return 0
