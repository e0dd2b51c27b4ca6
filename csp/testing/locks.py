"""Another process holding a run folder's lock, for tests of what a second run meets."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

_HOLDER = ("import sys; from csp.run.lock import RunLock; RunLock(sys.argv[1]).acquire(); "
           "print('held', flush=True); sys.stdin.read()")


def hold_lock(folder: Path) -> subprocess.Popen[str]:
    """A process holding `folder`'s lock until `release_lock` (it holds it once this returns)."""
    proc = subprocess.Popen([sys.executable, "-c", _HOLDER, str(folder)], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True)
    assert proc.stdout is not None
    line = proc.stdout.readline()
    if line.strip() != "held":
        proc.kill()
        raise RuntimeError(f"the lock holder did not take {folder}: {line!r}")
    return proc


def release_lock(proc: subprocess.Popen[str]) -> None:
    """End the holder: its lock goes with it."""
    assert proc.stdin is not None
    proc.stdin.close()
    proc.wait(timeout=30)
