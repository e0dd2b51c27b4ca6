"""The interpreter session's driver inside the sandbox: runs each cell once, in a worker that never sees the harness.

Run as main.py of a streamed sandbox program (csp.sandbox.session). This process, the driver, runs no
cell code: it reads one request per line on stdin ({"marker", "code", "variables", "timeout_s",
"cpu_s", "cap"}), hands the cell to its worker and writes one reply line on stdout: the marker, then
{"stdout", "stderr", "status", "submitted", ...} as JSON. The worker, forked before any cell ran, keeps
the interpreter state from call to call (nothing is replayed); it has neither the driver's stdin nor its
stdout (its own are /dev/null between calls, a pair of fresh pipes during one), and never the marker.
The driver is not dumpable, so the worker, of the same uid, cannot read its memory or take its fds.
What a call returns is what the driver read from that call's pipes while the call ran.
"""

import _signal  # type: ignore[import-not-found]  # the C module: signal.py would import enum
import ctypes
import json
import os
import select
import socket
import sys
import time

from capture import BoundedBuffer  # type: ignore[import-not-found]  # csp/sandbox/capture.py, given beside main.py

LIBC = ctypes.CDLL(None, use_errno=True)
PR_SET_DUMPABLE = 4


class _Submitted(BaseException):
    """Ends a cell that called SUBMIT (a BaseException, so a cell's `except Exception` does not swallow it)."""


def _send(ctl: socket.socket, header: dict, payload: bytes | None = None) -> None:
    """A message to the other side: a small JSON header, and a larger payload as a memfd when there is one."""
    fds = []
    if payload is not None:
        fd = os.memfd_create("csp-repl", 0)
        os.write(fd, payload)
        fds.append(fd)
    socket.send_fds(ctl, [json.dumps(header).encode()], fds)
    for fd in fds:
        os.close(fd)


def _payload(fd: int, limit: int = 1 << 30) -> tuple[bytes, int]:
    """At most `limit` bytes of a memfd and its whole size; the fd is closed."""
    try:
        size = os.fstat(fd).st_size
        return os.pread(fd, min(size, limit), 0), size
    finally:
        os.close(fd)


def _worker(ctl: socket.socket) -> None:
    """Run the cells the driver sends, one at a time, in one namespace; report each end on `ctl`."""
    import atexit
    import threading
    import traceback

    null = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(null, fd)
    namespace: dict = {"__name__": "__main__", "__builtins__": __builtins__}

    def submit(*args: object, **kwargs: object) -> None:
        value = kwargs if kwargs else (args[0] if len(args) == 1 else list(args))
        _send(ctl, {"submit": True}, json.dumps(value).encode())
        raise _Submitted

    namespace["SUBMIT"] = submit
    number = 0
    while True:
        data, fds, _, _ = socket.recv_fds(ctl, 1 << 16, 3)
        if not data:
            os._exit(0)
        request_fd, out, err = fds
        request = json.loads(_payload(request_fd)[0])
        os.dup2(out, 1)
        os.dup2(err, 2)
        os.close(out)
        os.close(err)
        namespace.update(request["variables"])
        status = "ok"
        try:
            exec(compile(request["code"], f"<cell {number}>", "exec"), namespace)
        except _Submitted:
            pass
        except SystemExit as stop:
            status = "ok" if stop.code in (None, 0) else f"exit:{stop.code}"
        except BaseException as error:  # noqa: BLE001 - the cell's error is its call's result
            frames = error.__traceback__.tb_next if error.__traceback__ is not None else None
            traceback.print_exception(type(error), error, frames)
            status = "error"
        # What a program's exit would do, per call: its threads finish, its exit handlers run.
        for thread in threading.enumerate():
            if thread is not threading.main_thread() and not thread.daemon:
                thread.join()
        atexit._run_exitfuncs()
        sys.stdout.flush()
        sys.stderr.flush()
        LIBC.fflush(None)
        os.dup2(null, 1)
        os.dup2(null, 2)
        number += 1
        _send(ctl, {"done": status})


def _start() -> tuple[int, socket.socket]:
    ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
    pid = os.fork()
    if pid == 0:
        ours.close()
        _worker(theirs)
        os._exit(0)
    theirs.close()
    return pid, ours


def _message(reply: dict, data: bytes, fds: list[int], cap: int) -> None:
    """Take in one message of the worker: a submission (the first one counts) or the cell's end."""
    try:
        header = json.loads(data)
    except ValueError:
        header = None  # the worker is the cells' process: what it sends is never trusted to parse
    if isinstance(header, dict) and header.get("submit") is True and fds and reply["submitted"] is None:
        submitted, size = _payload(fds.pop(0), cap + 1)
        reply["submitted"] = submitted.decode("utf-8", "replace") if size <= cap else None
        reply["submitted_bytes"] = size
    elif isinstance(header, dict) and isinstance(header.get("done"), str):
        reply["status"] = header["done"]
    for fd in fds:
        os.close(fd)


def _sweep(worker: int) -> None:
    """Kill every process of this uid but the driver, its worker and its parent: what earlier cells left
    running (a child reading the worker's socket could otherwise take the next call in its place)."""
    keep, uid = {os.getpid(), worker, os.getppid()}, os.getuid()
    for _ in range(50):  # a process forking as fast as it is killed is outrun, not waited for
        found = []
        for entry in os.scandir("/proc"):
            if entry.name.isdigit() and int(entry.name) not in keep:
                try:
                    if entry.stat().st_uid == uid:
                        found.append(int(entry.name))
                except OSError:
                    pass
        if not found:
            return
        for pid in found:
            try:
                os.kill(pid, _signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        time.sleep(0.001)


def _drain(ctl: socket.socket) -> None:
    """Drop what the worker's socket holds from before this call (a submission sent between calls)."""
    ctl.setblocking(False)
    try:
        while True:
            data, fds, _, _ = socket.recv_fds(ctl, 1 << 16, 4)
            for fd in fds:
                os.close(fd)
            if not data:
                return  # the worker is gone: the call finds out
    except BlockingIOError:
        pass
    finally:
        ctl.setblocking(True)


def _call(pid: int, ctl: socket.socket, request: dict) -> tuple[dict, bool]:
    """Run one cell in the worker; its reply, and whether the worker is still alive."""
    _sweep(pid)
    _drain(ctl)
    out_r, out_w = os.pipe()
    err_r, err_w = os.pipe()
    request_fd = os.memfd_create("csp-request", 0)
    os.write(request_fd, json.dumps({"code": request["code"], "variables": request["variables"]}).encode())
    try:
        socket.send_fds(ctl, [b"call"], [request_fd, out_w, err_w])
    except OSError:
        pass  # the worker ended between calls: its socket reads as closed below
    for fd in (request_fd, out_w, err_w):
        os.close(fd)
    cap = request["cap"]
    captures = {out_r: BoundedBuffer(cap), err_r: BoundedBuffer(cap)}
    clock = ((~pid) << 3) | 2  # the worker's CPU clock (MAKE_PROCESS_CPUCLOCK)
    cpu_start = time.clock_gettime(clock)
    deadline = time.monotonic() + request["timeout_s"]
    reply: dict = {"status": None, "submitted": None}
    alive = True
    open_fds = [out_r, err_r, ctl.fileno()]
    while reply["status"] is None:
        try:
            used = time.clock_gettime(clock) - cpu_start
        except OSError:  # no such process any more
            used = 0.0
        if time.monotonic() > deadline or used > request["cpu_s"]:
            reply["status"] = "timeout" if time.monotonic() > deadline else "cpu"
            break
        ready, _, _ = select.select(open_fds, [], [], 0.05)
        for fd in ready:
            if fd == ctl.fileno():
                data, fds, _, _ = socket.recv_fds(ctl, 1 << 16, 1)
                if not data:
                    reply["status"] = "died"
                    open_fds.remove(fd)
                    break
                _message(reply, data, fds, cap)
            else:
                chunk = os.read(fd, 1 << 16)
                if chunk:
                    captures[fd].feed(chunk)
                else:
                    open_fds.remove(fd)
    if reply["status"] in ("timeout", "cpu", "died"):
        alive = False
        try:
            os.kill(pid, _signal.SIGKILL)
        except ProcessLookupError:
            pass
        _, code = os.waitpid(pid, 0)
        if reply["status"] == "died":
            reply["status"] = f"signal:{os.WTERMSIG(code)}" if os.WIFSIGNALED(code) else f"exit:{os.WEXITSTATUS(code)}"
    for fd in (out_r, err_r):  # what the cell wrote before it ended, not what something it left writes later
        os.set_blocking(fd, False)
        try:
            while chunk := os.read(fd, 1 << 16):
                captures[fd].feed(chunk)
        except BlockingIOError:
            pass
        os.close(fd)
    reply["stdout"], reply["stderr"] = captures[out_r].text("stdout"), captures[err_r].text("stderr")
    reply["stdout_truncated"] = captures[out_r].truncated
    return reply, alive


def main() -> None:
    if LIBC.prctl(PR_SET_DUMPABLE, 0, 0, 0, 0):
        raise OSError(ctypes.get_errno(), "could not make the driver non-dumpable")
    requests = os.fdopen(0, "rb", buffering=0)
    pid, ctl = _start()
    for line in iter(requests.readline, b""):
        request = json.loads(line)
        reply, alive = _call(pid, ctl, request)
        reply["restarted"] = not alive
        os.write(1, (request["marker"] + json.dumps(reply) + "\n").encode())
        if not alive:  # a fresh worker, forked before the next request (and its marker) is read
            ctl.close()
            pid, ctl = _start()
    ctl.close()
    os.waitpid(pid, 0)


main()
