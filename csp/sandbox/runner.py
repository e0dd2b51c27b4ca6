"""Run one program in the sandbox: spawn, stream output without deadlock, enforce time, reap, classify."""

from __future__ import annotations

import asyncio
import os
import select
import selectors
import shutil
import signal
import time

from csp.sandbox.capture import BoundedBuffer
from csp.sandbox.isolation import _memfd, build, isolation_mode, kill_uid
from csp.sandbox.models import Execution, SandboxConfig
from csp.sandbox.slots import POOL
from csp.sandbox.spawner import SPAWNER

_DRAIN_S = 0.5  # how long pipes may stay open after the program exits (fallbacks: orphans holding them)


def set_concurrency(n: int) -> None:
    """Bound the number of programs running at once across all threads (default: CPU count)."""
    POOL.resize(n)


def concurrency() -> int:
    """Current bound on simultaneous programs."""
    return POOL.capacity


def run(
    code: str,
    *,
    timeout_s: float = 50,
    memory_mb: int = 2048,
    cpu_s: float | None = None,
    stdin: str | None = None,
    files: dict[str, str] | None = None,
    config: SandboxConfig | None = None,
) -> Execution:
    """Run Python `code` as `main.py` in a fresh sandbox; thread-safe, blocks for a free slot."""
    cfg = (config or SandboxConfig()).model_copy(
        update={"timeout_s": timeout_s, "memory_mb": memory_mb, "cpu_s": cpu_s}
    )
    SandboxConfig.model_validate(cfg.model_dump())
    all_files = {**(files or {}), "main.py": code}
    mode = isolation_mode()
    with POOL.slot():
        return _run(mode, cfg, all_files, stdin)


async def run_async(code: str, **kwargs) -> Execution:
    """`run` for asyncio callers: the blocking work happens on a worker thread."""
    return await asyncio.to_thread(run, code, **kwargs)


def _kill(pid: int) -> None:
    try:
        os.killpg(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _run(mode, cfg: SandboxConfig, files: dict[str, str], stdin: str | None) -> Execution:
    launch = build(mode, cfg, files)
    stdin_fd = _memfd("stdin", stdin.encode()) if stdin is not None else os.open(os.devnull, os.O_RDONLY)
    out_r, out_w = os.pipe()
    err_r, err_w = os.pipe()
    start = time.monotonic()
    try:
        pid, generation = SPAWNER.spawn(launch.argv, launch.env, launch.cwd,
                            {0: stdin_fd, 1: out_w, 2: err_w, **{fd: fd for fd in launch.pass_fds}}, launch.limits)
    except BaseException as error:
        for fd in (out_r, err_r):
            os.close(fd)
        _cleanup(launch)
        if not isinstance(error, OSError):
            raise
        return Execution(stdout="", stderr=f"sandbox failed to start: {error}", exit_code=None,
                         killed_reason="start", wall_s=0.0, cpu_s=0.0, peak_memory_mb=0.0, isolation=mode)
    finally:
        for fd in (out_w, err_w, stdin_fd, *launch.pass_fds):
            os.close(fd)
        launch.pass_fds = []
    killed: str | None = "error"
    try:
        out, err, killed = _supervise(pid, out_r, err_r, cfg, start)
    finally:
        if killed and launch.uid is not None:
            # Kill the program by its own uid while bwrap lives: bwrap then reaps the namespace's init
            # itself, so nothing is orphaned half-dead when we return.
            kill_uid(launch.uid)
            _await_exit(pid, 1.0)
        _kill(pid)  # anything left in the group dies before the pid is reaped (so it cannot be reused)
        _await_exit(pid, 5.0)
        status, maxrss_kib, cpu = SPAWNER.reap(pid, generation)
        os.close(out_r)
        os.close(err_r)
        _cleanup(launch)
    code = os.waitstatus_to_exitcode(status) if status is not None else None
    wall = time.monotonic() - start
    stderr = err.text("stderr")
    if code is None:
        killed = killed or "launcher"
        stderr += "\n[csp.sandbox: the program killed its launcher; exit status unknown]\n"
    return Execution(
        stdout=out.text("stdout"), stderr=stderr, exit_code=code, timed_out=killed == "timeout",
        killed_reason=killed or _reason(code, cpu, cfg, stderr, mode), wall_s=wall, cpu_s=cpu,
        peak_memory_mb=maxrss_kib / 1024, stdout_truncated=out.truncated, stderr_truncated=err.truncated,
        isolation=mode,
    )


def _await_exit(pid: int, limit_s: float) -> None:
    try:
        fd = os.pidfd_open(pid)
    except ProcessLookupError:  # already reaped elsewhere (its spawner was killed)
        return
    try:
        select.select([fd], [], [], limit_s)
    finally:
        os.close(fd)


def _supervise(pid: int, out_r: int, err_r: int, cfg: SandboxConfig, start: float):
    """Read both pipes and watch the process until it exits or a limit trips; returns captures and kill reason."""
    out, err = BoundedBuffer(cfg.output_cap_bytes), BoundedBuffer(cfg.output_cap_bytes)
    buffers = {out_r: out, err_r: err}
    sel = selectors.DefaultSelector()
    for fd in buffers:
        sel.register(fd, selectors.EVENT_READ)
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
        while sel.get_map():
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
                chunk = os.read(key.fd, 1 << 16)
                if not chunk:
                    sel.unregister(key.fd)
                    continue
                buffers[key.fd].feed(chunk)
                if out.total + err.total > max_output:
                    killed = "output"
                    return out, err, killed
    finally:
        sel.close()
        os.close(pidfd)
    return out, err, killed


def _reason(code: int | None, cpu: float, cfg: SandboxConfig, stderr: str, mode) -> str | None:
    """Why a program that we did not kill ended badly, when the evidence says so."""
    if code == 0:
        return None
    signum = -code if code < 0 else code - 128 if mode != "subprocess" and 128 < code <= 128 + 64 else 0
    if signum in (signal.SIGXCPU, signal.SIGKILL) and cpu >= cfg.cpu_limit() - 0.1:
        return "cpu"
    tail = stderr[-2000:]
    if "MemoryError" in tail or "Cannot allocate memory" in tail:
        return "memory"
    if "BlockingIOError" in tail and "Resource temporarily unavailable" in tail:
        return "processes"
    return f"signal:{signum}" if signum else None


def _cleanup(launch) -> None:
    if launch.host_dir:
        shutil.rmtree(launch.host_dir, ignore_errors=True)
