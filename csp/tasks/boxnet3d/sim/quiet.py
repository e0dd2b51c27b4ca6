"""pybullet with its C-level banners (build time, argv) kept off stdout, which may carry JSON."""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
import threading
from collections.abc import Iterator

# fd 1 is the process's, not a thread's: two threads swapping it at once would each save the other's
# /dev/null and leave it there, and every later line on stdout (a run's summary table) would be lost.
_SWAPPING = threading.RLock()


def _flush_c_stdio() -> None:
    # libc buffers a piped stdout; flush while fd 1 still points at /dev/null.
    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):
        pass


@contextlib.contextmanager
def silenced() -> Iterator[None]:
    """Send file descriptor 1 to /dev/null for the duration (C code writes there directly), one thread at a time."""
    with _SWAPPING:
        sys.stdout.flush()
        try:
            saved = os.dup(1)
        except OSError:  # no usable stdout: nothing to protect
            yield
            return
        null = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(null, 1)
            yield
        finally:
            _flush_c_stdio()
            os.dup2(saved, 1)
            os.close(saved)
            os.close(null)


with silenced():
    import pybullet  # noqa: E402

__all__ = ["pybullet", "silenced"]
