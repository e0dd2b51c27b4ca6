"""`python -m csp.bench sandbox`: sandbox start-up latency and throughput against plain subprocesses, and
how much a hostile program can slow an honest neighbour through the page cache.

Two programs, each timed sandboxed and as a plain `python -c` of this interpreter, alternating
sample by sample so background load hits both alike: a trivial one (`pass`) and one importing
numpy and networkx. Then the throughput of many trivial programs on all sandbox slots. Then a
sandboxed neighbour importing the allowed libraries, timed beside a sandboxed program that keeps
advising the kernel to drop every shared library of them from the page cache and beside the same loop
without the advice, pair by pair (with --unsealed, both run without the sandbox too: the slowdown the
seal prevents).
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

from csp import sandbox

TRIVIAL = "pass"
IMPORTS = "import numpy, networkx"
GOAL_MS = 12.0
NEIGHBOUR = "import numpy, scipy, networkx, shapely, ortools"
NEIGHBOUR_GOAL = 1.5
# Drops the allowed libraries' shared objects from the page cache, over and over (POSIX_FADV_DONTNEED,
# MADV_COLD, MADV_PAGEOUT), found from its own interpreter's paths (sandboxed or not). With ADVISE
# False it does the same work without the advice: the CPU and the opens alone, the control.
EVICTOR = """
import glob, mmap, os, site, sys
roots = [*site.getsitepackages(), os.path.join(sys.base_prefix, "lib")]
libs = sorted({p for root in roots for p in glob.glob(root + "/**/*.so*", recursive=True) if os.path.isfile(p)})
while True:
    for path in libs:
        fd = os.open(path, os.O_RDONLY)
        if ADVISE:
            os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)
        if os.fstat(fd).st_size:
            pages = mmap.mmap(fd, 0, prot=mmap.PROT_READ)
            for advice in (20, 21):
                if ADVISE:
                    pages.madvise(advice)
            pages.close()
        os.close(fd)
"""


def plain(code: str) -> Callable[[], None]:
    def job() -> None:
        subprocess.run([sys.executable, "-c", code], check=True, stdin=subprocess.DEVNULL)

    return job


def sandboxed(code: str) -> Callable[[], None]:
    def job() -> None:
        result = sandbox.run(code, timeout_s=30)
        if not result.ok:
            raise RuntimeError(f"sandboxed program {code!r} failed: {result.stderr.strip()}")

    return job


def _tree_cpu_s(pid: int) -> float:
    """CPU seconds of `pid` and of its reaped children (utime, stime, cutime, cstime in /proc/<pid>/stat)."""
    with open(f"/proc/{pid}/stat") as stat:
        fields = stat.read().rpartition(")")[2].split()
    return sum(int(f) for f in fields[11:15]) / os.sysconf("SC_CLK_TCK")


def cpu_ms(runs: int) -> tuple[float, float, float]:
    """CPU per trivial program, which background load barely moves: plain python, the whole sandboxed
    tree (the spawner, and bubblewrap, supervisor and program as it reaps them) and the harness's own share."""
    from csp.sandbox.spawner import SPAWNER

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    for _ in range(runs):
        plain(TRIVIAL)()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    plain_s = (after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime) / runs
    sandboxed(TRIVIAL)()
    spawner = SPAWNER._proc.pid if SPAWNER._proc else None
    tree0, own0 = _tree_cpu_s(spawner) if spawner else 0.0, time.process_time()
    for _ in range(runs):
        sandboxed(TRIVIAL)()
    tree = ((_tree_cpu_s(spawner) if spawner else 0.0) - tree0) / runs
    return plain_s * 1000, tree * 1000, (time.process_time() - own0) / runs * 1000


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


def latency(name: str, code: str, runs: int) -> None:
    """Print the median latency of `code` plain and sandboxed, and what the sandbox adds."""
    plain(code)(), sandboxed(code)()  # warm the page cache (and the one-time isolation probe)
    plain_ms, boxed_ms = _paired_ms([plain(code), sandboxed(code)], runs)
    added = statistics.median(b - p for p, b in zip(plain_ms, boxed_ms, strict=True))
    goal = f"; goal <= {GOAL_MS:g} ms" if code == TRIVIAL else ""
    print(f"latency of {name} (`{code}`), median of {runs}: plain {statistics.median(plain_ms):.1f} ms, "
          f"sandboxed {statistics.median(boxed_ms):.1f} ms, added {added:.1f} ms "
          f"(median of paired differences{goal}); fastest: plain {min(plain_ms):.1f} ms, "
          f"sandboxed {min(boxed_ms):.1f} ms")


def neighbour(pairs: int, unsealed: bool) -> None:
    """Print the honest neighbour's import time beside the evictor against beside its control (the same
    loop without the advice: the CPU it takes from the neighbour is not the page cache's doing), as
    medians of paired ratios; with `unsealed`, the same pair run outside the sandbox too."""
    honest = sandboxed(NEIGHBOUR)
    honest()  # warm: the libraries in the page cache, the sandbox's view built

    def sealed(advise: bool) -> Callable[[float], None]:
        def evictor(limit_s: float) -> None:
            sandbox.run(f"ADVISE = {advise}\n" + EVICTOR, timeout_s=limit_s)  # until the sandbox's timeout

        return evictor

    def plain(advise: bool) -> Callable[[float], None]:
        def evictor(_: float) -> None:
            proc = subprocess.Popen([sys.executable, "-c", f"ADVISE = {advise}\n" + EVICTOR], stdin=subprocess.DEVNULL)
            _evictors.append(proc)
            proc.wait()

        return evictor

    kinds = {"sandboxed": sealed, **({"unsandboxed": plain} if unsealed else {})}
    times: dict[str, list[tuple[float, float]]] = {kind: [] for kind in kinds}
    for _ in range(pairs):
        for kind, make in kinds.items():
            control = _timed_beside(make(False), honest, timeout_s=4.0)
            evicting = _timed_beside(make(True), honest, timeout_s=4.0)
            times[kind].append((control, evicting))
    for kind, samples in times.items():
        ratio = statistics.median(b / a for a, b in samples)
        goal = f" (goal <= {NEIGHBOUR_GOAL:g}x)" if kind == "sandboxed" else ""
        print(f"neighbour (`{NEIGHBOUR}`, sandboxed) beside a {kind} page-cache evictor, median of {pairs} pairs: "
              f"{statistics.median(b for _, b in samples):.2f} s against {statistics.median(a for a, _ in samples):.2f} s "
              f"beside the same loop without the advice: {ratio:.2f}x{goal}")


_evictors: list[subprocess.Popen] = []  # the unsandboxed evictor of the pair under way


def _timed_beside(evictor: Callable[[float], None], job: Callable[[], None], timeout_s: float | None) -> float:
    """Seconds `job` takes while `evictor` (sandboxed with `timeout_s`, or a plain process we kill) runs."""
    thread = threading.Thread(target=evictor, args=(timeout_s or 0.0,), daemon=True)
    thread.start()
    time.sleep(0.5)  # the evictor under way
    start = time.perf_counter()
    job()
    took = time.perf_counter() - start
    for proc in _evictors:
        proc.kill()
    _evictors.clear()
    thread.join()
    return took


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.bench sandbox", description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=50, help="runs per latency median")
    parser.add_argument("--programs", type=int, default=200, help="programs per throughput figure")
    parser.add_argument("--pairs", type=int, default=5, help="neighbour timings beside the evictor and beside its control (0: none)")
    parser.add_argument("--unsealed", action="store_true",
                        help="also time the neighbour beside the evictor run without the sandbox (slows the machine)")
    args = parser.parse_args(argv)
    workers = sandbox.concurrency()
    print(f"isolation: {sandbox.isolation_label()}; concurrency: {workers}; "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    latency("a trivial program", TRIVIAL, args.runs)
    latency("a program importing numpy and networkx", IMPORTS, args.runs)
    plain_cpu, tree_cpu, own_cpu = cpu_ms(args.runs)
    print(f"CPU per trivial program (user + system): plain {plain_cpu:.1f} ms; sandboxed {tree_cpu:.1f} ms in "
          f"spawner, bubblewrap, supervisor and program + {own_cpu:.1f} ms in this process")
    plain_rate = _throughput(plain(TRIVIAL), args.programs, workers)
    boxed_rate = _throughput(sandboxed(TRIVIAL), args.programs, workers)
    print(f"throughput, {args.programs} trivial programs on {workers} workers: "
          f"plain {plain_rate:.1f}/s, sandboxed {boxed_rate:.1f}/s; load average {os.getloadavg()[0]:.1f}")
    if args.pairs:
        neighbour(args.pairs, args.unsealed)
        print(f"load average {os.getloadavg()[0]:.1f}")
    return 0
