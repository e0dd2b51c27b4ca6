"""Run one program in the sandbox: spawn, stream output without deadlock, enforce time, reap, classify."""

from __future__ import annotations

import ast
import asyncio
import os
import select
import selectors
import shutil
import signal
import time
from collections.abc import Callable
from contextlib import nullcontext
from dataclasses import dataclass
from typing import Any

from csp.sandbox import cgroups, seccomp
from csp.sandbox.capture import BoundedBuffer
from csp.sandbox.cgroups import RunGroup, Usage
from csp.sandbox.isolation import Launch, _memfd, build, checked_mode, kill_uid
from csp.sandbox.models import Execution, Isolation, SandboxConfig
from csp.sandbox.slots import POOL, SlotPool, current_pool
from csp.sandbox.spawner import SPAWNER

# Numbers of the spawner's network namespaces: each held by one run, from its start until everything it
# started is dead, whichever pool its slot came from (two pools both hand out slot 0).
NETNS = SlotPool(1 << 16)
_DRAIN_S = 0.5  # how long pipes may stay open after the program exits (fallbacks: orphans holding them)


def set_concurrency(n: int) -> None:
    """Bound the number of programs running at once across the process's threads (default: CPU count).

    Programs run inside `bounded_by(pool)` are bounded by that pool instead."""
    POOL.resize(n)


def concurrency() -> int:
    """The process's current bound on simultaneous programs (outside any `bounded_by`)."""
    return POOL.capacity


@dataclass
class Stream:
    """A program talked to while it runs (csp.sandbox.session): its stdin is `stdin_fd` (the read end of
    the caller's pipe), every stdout chunk goes to `on_stdout` as it arrives, and `stop_fd` turning
    readable kills it (killed_reason 'stopped'). It holds no slot of the pool: its caller takes one
    for each request it makes."""

    stdin_fd: int
    on_stdout: Callable[[bytes], None]
    stop_fd: int


def run(
    code: str,
    *,
    timeout_s: float | None = None,
    memory_mb: int | None = None,
    cpu_s: float | None = None,
    stdin: str | None = None,
    files: dict[str, str] | None = None,
    config: SandboxConfig | None = None,
    stream: Stream | None = None,
) -> Execution:
    """Run Python `code` as `main.py` in a fresh sandbox; thread-safe, blocks for a free slot.

    The limits are `config`'s (SandboxConfig's defaults when there is none: 50 s, 2048 MB, CPU time
    timeout_s + 1); `timeout_s`, `memory_mb` and `cpu_s`, when given, take precedence over `config`'s
    fields of the same name. The slot comes from `current_pool()` (see `bounded_by`). With `stream`, the
    program is fed and read while it runs (then `stdin` must be None)."""
    given = {"timeout_s": timeout_s, "memory_mb": memory_mb, "cpu_s": cpu_s}
    cfg = (config or SandboxConfig()).model_copy(update={k: v for k, v in given.items() if v is not None})
    SandboxConfig.model_validate(cfg.model_dump())
    all_files = {**(files or {}), "main.py": code}
    mode = checked_mode()
    if stream is not None and stdin is not None:
        raise ValueError("a streamed program reads its stdin from the stream")
    # A streamed program (a session) idles between calls: its caller takes a slot per call instead.
    with nullcontext() if stream else current_pool().slot(), NETNS.slot() as netns:
        return _run(mode, cfg, all_files, stdin, netns, stream)


async def run_async(code: str, **kwargs: Any) -> Execution:
    """`run` for asyncio callers: the blocking work happens on a worker thread."""
    return await asyncio.to_thread(run, code, **kwargs)


def _kill(pid: int) -> None:
    try:
        os.killpg(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _run(mode: Isolation, cfg: SandboxConfig, files: dict[str, str], stdin: str | None, netns: int,
         stream: Stream | None) -> Execution:
    group = _group(cfg)
    status_r, status_w = os.pipe()
    try:
        launch = build(mode, cfg, files, status_w, group.procs_files if group else [], netns)
    except BaseException:
        for fd in (status_r, status_w):
            os.close(fd)
        if group:
            group.remove()
        raise
    if stream is not None:
        stdin_fd = os.dup(stream.stdin_fd)
    else:
        stdin_fd = _memfd("stdin", stdin.encode()) if stdin is not None else os.open(os.devnull, os.O_RDONLY)
    out_r, out_w = os.pipe()
    err_r, err_w = os.pipe()
    start = time.monotonic()
    try:
        pid, generation = SPAWNER.spawn(launch.argv, launch.env, launch.cwd,
                                        {0: stdin_fd, 1: out_w, 2: err_w, **launch.fds}, launch.limits, launch.setup)
    except BaseException as error:
        for fd in (out_r, err_r, status_r):
            os.close(fd)
        _cleanup(launch, group)
        if not isinstance(error, OSError):
            raise
        return Execution(stdout="", stderr=f"sandbox failed to start: {error}", exit_code=None,
                         killed_reason="start", wall_s=0.0, cpu_s=0.0, peak_memory_mb=0.0, isolation=mode)
    finally:
        for fd in {out_w, err_w, stdin_fd, *launch.fds.values()}:
            os.close(fd)
        launch.fds = {}
    killed: str | None = "error"
    try:
        out, err, killed = _supervise(pid, out_r, err_r, cfg, start, stream)
    finally:
        # Everything the program started dies before the launcher is reaped (so no pid can be reused).
        if group:
            group.kill()
        elif launch.uid is not None:
            kill_uid(launch.uid)
        _kill(pid)
        _await_exit(pid, 5.0)
        status, maxrss_kib, cpu = SPAWNER.reap(pid, generation)
        report = _report(status_r)
        usage = group.usage() if group else None
        for fd in (out_r, err_r, status_r):
            os.close(fd)
        _cleanup(launch, group)
    wall = time.monotonic() - start
    stderr = err.text("stderr")
    code: int | None = None
    children_cpu, cpu_killed = 0.0, False
    if report is not None and report.get("status") is not None:
        code = os.waitstatus_to_exitcode(report["status"])
        cpu, children_cpu, maxrss_kib = report["cpu"], report["children_cpu"], report["maxrss"]
        cpu_killed = report["cpu_killed"] is True
    elif killed is None:
        killed = "memory" if usage and usage.oom_kills else "launcher"
        stderr += "\n[csp.sandbox: the program's supervisor did not report; exit status unknown]\n"
    peak = usage.peak_bytes / (1 << 20) if usage and usage.peak_bytes else maxrss_kib / 1024
    return Execution(
        stdout=out.text("stdout"), stderr=stderr, exit_code=code, timed_out=killed == "timeout",
        killed_reason=killed or _reason(code, cpu, cpu_killed, cfg, usage), wall_s=wall, cpu_s=cpu, children_cpu_s=children_cpu,
        peak_memory_mb=peak, stdout_truncated=out.truncated, stderr_truncated=err.truncated,
        isolation=mode, cgroup=group.mode if group else "none", seccomp=seccomp.bpf() is not None,
    )


def _group(cfg: SandboxConfig) -> RunGroup | None:
    """The run's cgroup, when the host lets us make one (two extra pids: the launcher and the supervisor)."""
    if cgroups.mode()[0] == "none":
        return None
    return RunGroup(cfg.memory_mb << 20, cfg.max_processes + 2)


def _report(status_r: int) -> dict | None:
    """The supervisor's report (its child's wait status and rusage), or None when it wrote none."""
    os.set_blocking(status_r, False)
    data = b""
    try:
        while chunk := os.read(status_r, 4096):
            data += chunk
    except BlockingIOError:
        pass
    try:
        report = ast.literal_eval(data.decode())
    except (ValueError, SyntaxError, UnicodeDecodeError):
        return None
    return report if isinstance(report, dict) else None


def _await_exit(pid: int, limit_s: float) -> None:
    try:
        fd = os.pidfd_open(pid)
    except ProcessLookupError:  # already reaped elsewhere (its spawner was killed)
        return
    try:
        select.select([fd], [], [], limit_s)
    finally:
        os.close(fd)


def _supervise(pid: int, out_r: int, err_r: int, cfg: SandboxConfig, start: float,
               stream: Stream | None = None) -> tuple[BoundedBuffer, BoundedBuffer, str | None]:
    """Read both pipes and watch the process until it exits or a limit trips; returns captures and kill reason."""
    out, err = BoundedBuffer(cfg.output_cap_bytes), BoundedBuffer(cfg.output_cap_bytes)
    buffers = {out_r: out, err_r: err}
    sel = selectors.DefaultSelector()
    for fd in buffers:
        sel.register(fd, selectors.EVENT_READ)
    if stream is not None:
        sel.register(stream.stop_fd, selectors.EVENT_READ)
    try:
        pidfd = os.pidfd_open(pid)
    except ProcessLookupError:  # gone and reaped already: just drain the pipes
        pidfd, writer = os.pipe()  # a pipe with no writer is always readable: it reads as "exited"
        os.close(writer)
    sel.register(pidfd, selectors.EVENT_READ)
    deadline = start + cfg.timeout_s
    max_output = cfg.max_output_mb << 20
    killed: str | None = None
    try:
        while set(sel.get_map()) - {stream.stop_fd if stream else -1}:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                if pidfd in sel.get_map():
                    killed = "timeout"
                break
            for key, _ in sel.select(remaining):
                if key.fd == pidfd:
                    sel.unregister(pidfd)
                    deadline = min(deadline, time.monotonic() + _DRAIN_S)
                    continue
                if stream is not None and key.fd == stream.stop_fd:
                    return out, err, "stopped"
                chunk = os.read(key.fd, 1 << 16)
                if not chunk:
                    sel.unregister(key.fd)
                    continue
                buffers[key.fd].feed(chunk)
                if stream is not None and key.fd == out_r:
                    stream.on_stdout(chunk)
                if out.total + err.total > max_output:
                    killed = "output"
                    return out, err, killed
    finally:
        sel.close()
        os.close(pidfd)
    return out, err, killed


def _reason(code: int | None, cpu: float, cpu_killed: bool, cfg: SandboxConfig, usage: Usage | None) -> str | None:
    """Why a program that we did not kill ended badly, from facts only: its wait status and the kernel's counters.

    A limit is named only when its enforcement is what ended the program itself. What the program printed,
    its exit status and its children's CPU are never evidence: printing "MemoryError", exiting with 137,
    or waiting for children that burnt the CPU limit between them and then killing itself are what it did."""
    if code is None or code == 0:
        return None
    signum = -code if code < 0 else 0
    if signum == signal.SIGKILL and usage and usage.oom_kills:
        return "memory"  # the kernel's OOM killer, at the run's cgroup limit, is what sends SIGKILL here
    if cpu_killed or (signum in (signal.SIGXCPU, signal.SIGKILL) and cpu >= cfg.cpu_seconds()):
        return "cpu"  # the supervisor's kill at the limit, or RLIMIT_CPU's (its backstop) past it
    if usage and usage.pids_refused:
        return "processes"  # a fork or thread was refused at the cgroup's limit
    return f"signal:{signum}" if signum else None


def _cleanup(launch: Launch, group: RunGroup | None) -> None:
    if group:
        group.remove()
    if launch.host_dir:
        shutil.rmtree(launch.host_dir, ignore_errors=True)
