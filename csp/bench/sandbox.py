"""`python -m csp.bench sandbox`: sandbox start-up latency and throughput against plain subprocesses."""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

from csp import sandbox


def _plain() -> None:
    subprocess.run([sys.executable, "-c", "pass"], check=True, stdin=subprocess.DEVNULL)


def _sandboxed() -> None:
    result = sandbox.run("pass", timeout_s=30)
    if not result.ok:
        raise RuntimeError(f"trivial sandboxed program failed: {result.stderr.strip()}")


def _median_ms(job: Callable[[], None], runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        job()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1000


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
    # Interleave the two medians' samples in rounds so load from other users hits both alike.
    plain, boxed = [], []
    for _ in range(5):
        plain.append(_median_ms(_plain, max(1, args.runs // 5)))
        boxed.append(_median_ms(_sandboxed, max(1, args.runs // 5)))
    plain_ms, boxed_ms = statistics.median(plain), statistics.median(boxed)
    workers = sandbox.concurrency()
    print(f"isolation: {mode}; concurrency: {workers}")
    print(f"latency, median of {args.runs}: plain `python -c pass` {plain_ms:.1f} ms, "
          f"sandboxed {boxed_ms:.1f} ms, added {boxed_ms - plain_ms:.1f} ms (goal <= 30 ms)")
    plain_rate = _throughput(_plain, args.programs, workers)
    boxed_rate = _throughput(_sandboxed, args.programs, workers)
    print(f"throughput, {args.programs} trivial programs on {workers} workers: "
          f"plain {plain_rate:.1f}/s, sandboxed {boxed_rate:.1f}/s")
    return 0
