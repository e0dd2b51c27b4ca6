"""Tiny process spawner run as its own small interpreter, so children's peak-memory figures are their own.

A process exec'd directly by a large parent inherits that parent's peak RSS in its rusage; children of
this small server do not. Requests arrive on the SOCK_SEQPACKET socket whose fd is argv[1], as JSON with fds attached:
{"spawn": [path, argv, env, cwd, targets, rlimits]} -> {"pid": n} | {"error": s}; {"reap": pid} -> rusage.
"""

import fcntl
import json
import os
import resource
import socket
import sys

SOCK = socket.socket(fileno=int(sys.argv[1]))
SOCK.set_inheritable(False)


def spawn(path, argv, env, cwd, targets, limits, fds):
    # Move the received fds above every target (close-on-exec), so the dup2 calls cannot clobber them.
    floor = max([1000, *targets]) + 1
    moved = [fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, floor) for fd in fds]
    for fd in fds:
        os.close(fd)
    try:
        # This server is single-threaded and small, so a plain fork is cheap and safe here.
        pid = os.fork()
        if pid == 0:
            _child(path, argv, env, cwd, targets, limits, moved)
        return {"pid": pid}
    except OSError as error:
        return {"error": str(error)}
    finally:
        for fd in moved:
            os.close(fd)


def _child(path, argv, env, cwd, targets, limits, moved):
    try:
        os.setsid()
        for src, dst in zip(moved, targets, strict=True):
            os.dup2(src, dst)
        if cwd:
            os.chdir(cwd)
        for which, soft, hard in limits:
            resource.setrlimit(which, (soft, hard))
        os.execve(path, argv, env)
    except BaseException as error:  # noqa: BLE001 - the child must never return into the server loop
        os.write(2, f"csp.sandbox: could not start the program: {error}\n".encode())
    finally:
        os._exit(127)


def reap(pid):
    try:
        _, status, usage = os.wait4(pid, 0)
    except ChildProcessError as error:
        return {"error": str(error)}
    return {"status": status, "maxrss": usage.ru_maxrss, "cpu": usage.ru_utime + usage.ru_stime}


while True:
    try:
        data, fds, _, _ = socket.recv_fds(SOCK, 1 << 22, 64)
    except OSError:
        break
    if not data:
        break
    request = json.loads(data)
    reply = spawn(*request["spawn"], fds) if "spawn" in request else reap(request["reap"])
    SOCK.send(json.dumps(reply).encode())
