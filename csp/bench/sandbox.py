"""`python -m csp.bench sandbox`: sandbox start-up latency and throughput against plain subprocesses."""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

from csp import sandbox


def _plain() -> None:
    subprocess.run([sys.executable, "-c", "pass"], check=True, stdin=subprocess.DEVNULL)


_SANDBOX_CPU: list[float] = []


def _sandboxed() -> None:
    result = sandbox.run("pass", timeout_s=30)
    if not result.ok:
        raise RuntimeError(f"trivial sandboxed program failed: {result.stderr.strip()}")
    _SANDBOX_CPU.append(result.cpu_s)


def _plain_cpu_ms(runs: int) -> float:
    """CPU (user + system) per plain run: a figure that background load barely moves."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    for _ in range(runs):
        _plain()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime) / runs * 1000


def _paired_ms(jobs: list[Callable[[], None]], runs: int) -> list[list[float]]:
    """Wall times in ms, the jobs alternating sample by sample so background load hits them alike."""
    times: list[list[float]] = [[] for _ in jobs]
    for _ in range(runs):
        for job, samples in zip(jobs, times, strict=True):
            start = time.perf_counter()
            job()
            samples.append((time.perf_counter() - start) * 1000)
    return times


def _throughput(job: Callable[[], None], programs: int, workers: int) -> float:
    start = time.perf_counter()
    with ThreadPoolExecutor(workers) as pool:
        list(pool.map(lambda _: job(), range(programs)))
    return programs / (time.perf_counter() - start)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.bench sandbox", description=__doc__)
    parser.add_argument("--runs", type=int, default=50, help="runs per latency median")
    parser.add_argument("--programs", type=int, default=200, help="programs per throughput figure")
    args = parser.parse_args(argv)
    mode = sandbox.isolation_mode()
    _plain(), _sandboxed()  # warm the page cache and the one-time isolation probe
    plain, boxed = _paired_ms([_plain, _sandboxed], args.runs)
    plain_ms, boxed_ms = statistics.median(plain), statistics.median(boxed)
    added = statistics.median(b - p for p, b in zip(plain, boxed, strict=True))
    plain_cpu = _plain_cpu_ms(args.runs)
    boxed_cpu = statistics.mean(_SANDBOX_CPU[-args.runs:]) * 1000
    workers = sandbox.concurrency()
    print(f"isolation: {mode}; concurrency: {workers}; load average {os.getloadavg()[0]:.1f}")
    print(f"latency, median of {args.runs}: plain `python -c pass` {plain_ms:.1f} ms, sandboxed {boxed_ms:.1f} ms, "
          f"added {boxed_ms - plain_ms:.1f} ms (median of paired differences {added:.1f} ms; goal <= 30 ms)")
    print(f"latency, fastest of {args.runs}: plain {min(plain):.1f} ms, sandboxed {min(boxed):.1f} ms, "
          f"added {min(boxed) - min(plain):.1f} ms")
    print(f"CPU per trivial program (user + system, all processes): plain {plain_cpu:.1f} ms, "
          f"sandboxed {boxed_cpu:.1f} ms, added {boxed_cpu - plain_cpu:.1f} ms")
    plain_rate = _throughput(_plain, args.programs, workers)
    boxed_rate = _throughput(_sandboxed, args.programs, workers)
    print(f"throughput, {args.programs} trivial programs on {workers} workers: "
          f"plain {plain_rate:.1f}/s, sandboxed {boxed_rate:.1f}/s")
    return 0
