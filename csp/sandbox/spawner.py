"""Client of the small spawner process: start programs through it and collect their own rusage."""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import threading
from pathlib import Path

_SERVER = Path(__file__).with_name("_spawn_server.py")


class Spawner:
    """One shared spawner process; requests are serialised, each answered at once."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._sock: socket.socket | None = None
        self._proc: subprocess.Popen | None = None
        self._owner = os.getpid()
        self.generation = 0  # which server incarnation: a pid can only be reaped by the one that spawned it
        self._view: list | None = None  # the prepared /opt and /etc tree each new server builds (root only)

    def _ensure(self) -> socket.socket:
        if os.getpid() != self._owner:  # a forked copy of this process must not share the parent's server
            self._sock, self._proc, self._owner = None, None, os.getpid()
        if self._sock is None or (self._proc is not None and self._proc.poll() is not None):
            ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
            self._proc = subprocess.Popen(
                [sys.executable, "-I", "-S", "-B", str(_SERVER), str(theirs.fileno())],
                pass_fds=[theirs.fileno()], stdin=subprocess.DEVNULL, start_new_session=True,
                # Its environment is readable in /proc by programs of the same uid: give it nothing secret.
                env={"PATH": "/usr/local/bin:/usr/bin:/bin", "LANG": "C.UTF-8"},
            )
            theirs.close()
            self._sock = ours
            self.generation += 1
            if self._view is not None:
                socket.send_fds(ours, [json.dumps({"view": self._view}).encode()], [])
                reply = json.loads(ours.recv(1 << 16) or b'{"error": "spawner died"}')
                if "error" in reply:
                    raise OSError(f"sandbox view could not be built: {reply['error']}")
        return self._sock

    def set_view(self, folder: str, entries: list[tuple[str, str, str]]) -> None:
        """Have every spawner build this tree under `folder` in its own mount namespace (see build_view)."""
        with self._lock:
            if self._view is None:
                self._view = [folder, entries]
                if self._proc is not None:  # the running server has none yet: replace it
                    self._proc.kill()
                    self._proc.wait()
                    self._sock, self._proc = None, None

    def _ask(self, request: dict, fds: list[int], generation: int | None = None) -> dict:
        with self._lock:
            sock = self._ensure()
            if generation is not None and generation != self.generation:
                raise OSError("sandbox spawner was restarted")
            try:
                socket.send_fds(sock, [json.dumps(request).encode()], fds)
                reply = sock.recv(1 << 16)
            except OSError:
                reply = b""
            if not reply:
                # A program may kill its parent (this server, under the subprocess fallback): start afresh next time.
                sock.close()
                self._sock = None
                raise OSError("sandbox spawner died")
            return json.loads(reply)

    def spawn(self, argv: list[str], env: dict[str, str], cwd: str | None, fds: dict[int, int],
              limits: list[tuple[int, int, int]], setup: dict | None = None) -> tuple[int, int]:
        """Start `argv` in a new session, `fds` mapped {target: our fd}, under rlimits (resource, soft, hard),
        after the `setup` _spawn_server.py describes (cgroups, a private tmpfs, a masked view).

        Returns the pid and the server generation that must reap it."""
        path = _which(argv[0], env["PATH"])
        request = {"spawn": [path, argv, env, cwd, list(fds), limits, setup or {}]}
        try:
            reply = self._ask(request, list(fds.values()))
        except OSError:
            reply = self._ask(request, list(fds.values()))  # once more, with a fresh server
        if "error" in reply:
            raise OSError(reply["error"])
        return int(reply["pid"]), self.generation

    def reap(self, pid: int, generation: int) -> tuple[int | None, float, float]:
        """Wait status, peak RSS in KiB and CPU seconds of an exited child (status None if lost)."""
        try:
            reply = self._ask({"reap": pid}, [], generation)
        except OSError:
            return None, 0.0, 0.0
        if "error" in reply:
            return None, 0.0, 0.0
        return reply["status"], reply["maxrss"], reply["cpu"]


def _which(program: str, path: str) -> str:
    if "/" in program:
        return program
    for folder in path.split(":"):
        candidate = os.path.join(folder, program)
        if os.access(candidate, os.X_OK):
            return candidate
    raise OSError(f"{program} not found on the sandbox PATH")


SPAWNER = Spawner()
