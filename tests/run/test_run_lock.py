"""The run folder's lock: a second run on a folder in use is refused in one line naming the holder, and
the lock of a process that died is taken over without a word."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from csp.run.lock import LOCK_FILE, FolderInUse, LockHolder, RunLock
from csp.testing.locks import hold_lock, release_lock


def test_a_second_run_meets_one_line_naming_the_holder(tmp_path: Path) -> None:
    holder = hold_lock(tmp_path)
    try:
        with pytest.raises(FolderInUse) as refused:
            RunLock(tmp_path).acquire()
    finally:
        release_lock(holder)
    message = str(refused.value)
    assert "\n" not in message and f"pid {holder.pid} on " in message and "choose another hydra.run.dir" in message


def test_the_lock_is_free_once_its_holder_ends(tmp_path: Path) -> None:
    release_lock(hold_lock(tmp_path))
    RunLock(tmp_path).acquire().release()


def test_a_killed_holders_lock_is_taken_over(tmp_path: Path) -> None:
    holder = hold_lock(tmp_path)
    os.kill(holder.pid, signal.SIGKILL)  # no chance to release: the kernel drops its flock
    holder.wait()
    stale = LockHolder.model_validate_json((tmp_path / LOCK_FILE).read_text())
    assert stale.pid == holder.pid  # its name is still in the file
    lock = RunLock(tmp_path).acquire()
    try:
        assert LockHolder.model_validate_json((tmp_path / LOCK_FILE).read_text()).pid == os.getpid()
    finally:
        lock.release()


def test_one_process_may_hold_a_folder_twice_and_frees_it_after_both(tmp_path: Path) -> None:
    first, second = RunLock(tmp_path).acquire(), RunLock(tmp_path).acquire()
    first.release()
    probe = [sys.executable, "-c", "import sys; from csp.run.lock import RunLock; RunLock(sys.argv[1]).acquire()",
             str(tmp_path)]
    assert subprocess.run(probe, capture_output=True).returncode != 0  # still held by `second`
    second.release()
    assert subprocess.run(probe, capture_output=True).returncode == 0
