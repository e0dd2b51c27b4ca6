"""The run folder's lock: one run writes a folder at a time, and a second one is told who holds it.

The lock is the kernel's `flock` on `run.lock` in the folder, so it is released when its process
ends in any way (a crash or a SIGKILL included): a lock file left by a dead run holds no lock and the
next run takes it over. The file's text names the holder for the refusal's message. Within one process
the lock is shared (counted), so code that builds two runs of one folder in turn is not refused by itself.
"""

from __future__ import annotations

import fcntl
import os
import socket
import threading
from datetime import UTC, datetime
from pathlib import Path
from types import TracebackType

from pydantic import BaseModel, ValidationError

from csp.errors import UsageError

LOCK_FILE = "run.lock"

# This process's locks: path -> [descriptor, holders]. flock refuses a second descriptor even in-process.
_HELD: dict[Path, list[int]] = {}
_HELD_GUARD = threading.Lock()


class LockHolder(BaseModel):
    """Who holds a run folder: the process, its machine and when it took the folder."""

    pid: int
    host: str
    since: datetime

    def describe(self) -> str:
        return f"pid {self.pid} on {self.host}, since {self.since:%Y-%m-%d %H:%M:%S} UTC"


class FolderInUse(UsageError):
    """Another live run holds the folder."""


class RunLock:
    """Held while a run writes its folder; `acquire` refuses in one line when another run holds it."""

    def __init__(self, folder: Path):
        self.path = (Path(folder) / LOCK_FILE).absolute()
        self._held = False

    def acquire(self) -> RunLock:
        with _HELD_GUARD:
            if self._held:
                return self
            held = _HELD.get(self.path)
            if held is not None:
                held[1] += 1
            else:
                _HELD[self.path] = [self._take(), 1]
            self._held = True
        return self

    def _take(self) -> int:
        """The flock on the lock file, with this process named in it; refused when another process holds it."""
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = self._holder(fd)
            os.close(fd)
            who = holder.describe() if holder else "a process that has not named itself yet"
            raise FolderInUse(f"{self.path.parent} is in use by another run ({who}); wait for it to end, "
                              "or choose another hydra.run.dir") from None
        holder = LockHolder(pid=os.getpid(), host=socket.gethostname(), since=datetime.now(UTC))
        os.ftruncate(fd, 0)
        os.pwrite(fd, holder.model_dump_json().encode(), 0)
        return fd

    @staticmethod
    def _holder(fd: int) -> LockHolder | None:
        try:
            return LockHolder.model_validate_json(os.pread(fd, 4096, 0))
        except (OSError, ValidationError):
            return None  # the holder is between taking the lock and writing its name

    def release(self) -> None:
        with _HELD_GUARD:
            if not self._held:
                return
            self._held = False
            held = _HELD[self.path]
            held[1] -= 1
            if held[1] == 0:
                del _HELD[self.path]
                os.close(held[0])  # closing the descriptor releases the flock

    def __enter__(self) -> RunLock:
        return self.acquire()

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.release()
