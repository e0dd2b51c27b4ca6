"""Tiny process spawner run as its own small interpreter, so children's peak-memory figures are their own.

A process exec'd directly by a large parent inherits that parent's peak RSS in its rusage; children of
this small server do not. Requests arrive on the SOCK_SEQPACKET socket whose fd is argv[1], as JSON with fds attached:
{"spawn": [path, argv, env, cwd, targets]} -> {"pid": n} | {"error": s}; {"reap": pid} -> rusage.
"""

import fcntl
import json
import os
import socket
import sys

SOCK = socket.socket(fileno=int(sys.argv[1]))
SOCK.set_inheritable(False)


def spawn(path, argv, env, cwd, targets, fds):
    # Move the received fds above every target (close-on-exec), so the dup2 actions cannot clobber them.
    floor = max([1000, *targets]) + 1
    moved = [fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, floor) for fd in fds]
    for fd in fds:
        os.close(fd)
    try:
        actions = [(os.POSIX_SPAWN_DUP2, src, dst) for src, dst in zip(moved, targets, strict=True)]
        if cwd:
            return {"pid": _spawn_in(cwd, path, argv, env, actions)}
        return {"pid": os.posix_spawn(path, argv, env, file_actions=actions, setsid=True)}
    except OSError as error:
        return {"error": str(error)}
    finally:
        for fd in moved:
            os.close(fd)


def _spawn_in(cwd, path, argv, env, actions):
    # posix_spawn has no portable chdir action here: switch, spawn, switch back (requests are serial).
    here = os.getcwd()
    os.chdir(cwd)
    try:
        return os.posix_spawn(path, argv, env, file_actions=actions, setsid=True)
    finally:
        os.chdir(here)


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
