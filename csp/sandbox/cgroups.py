"""One kernel control group per program: memory and process limits for the whole tree, and its counters.

Detected once per process, strongest first: cgroup v2 with the memory and pids controllers
delegated below this process's own cgroup, else the v1 `memory` and `pids` hierarchies. The
group is made *below* the cgroup this process already runs in, so any limit the host puts on the
harness still holds for its programs. Where neither can be made (not root, no delegation) the
sandbox keeps per-process rlimits and says so once, loudly.
"""

from __future__ import annotations

import atexit
import functools
import itertools
import logging
import os
import signal
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

log = logging.getLogger("csp.sandbox")

CgroupMode = Literal["v2", "v1", "none"]
ROOT = Path("/sys/fs/cgroup")
_GROUP = f"csp-sandbox-{os.getpid()}"
_ids = itertools.count()
_lock = threading.Lock()


def _own(controller: str) -> Path | None:
    """This process's cgroup path in a v1 hierarchy ("" for v2), from /proc/self/cgroup."""
    for line in Path("/proc/self/cgroup").read_text().splitlines():
        _, controllers, path = line.split(":", 2)
        if controller in controllers.split(","):
            return Path(path.lstrip("/"))
    return None


def _v2_base() -> Path | None:
    for mount in (ROOT, ROOT / "unified"):
        if (mount / "cgroup.controllers").exists():
            own = _own("")
            return mount / own if own is not None else None
    return None


def _sweep(base: Path) -> None:
    """Remove the (empty) group folders of harness processes that are gone."""
    for folder in base.glob("csp-sandbox-*"):
        pid = folder.name.rpartition("-")[2]
        if pid.isdigit() and int(pid) != os.getpid() and not Path(f"/proc/{pid}").exists():
            for run in folder.glob("run-*"):
                try:
                    run.rmdir()
                except OSError:
                    pass
            try:
                folder.rmdir()
            except OSError:
                pass


def _try_base(base: Path, enable: str | None) -> Path | None:
    """A writable folder for this process's run groups under `base`, or None."""
    try:
        _sweep(base)
        if enable:
            controllers = (base / "cgroup.controllers").read_text().split()
            if not {"memory", "pids"} <= set(controllers):
                return None
        group = base / _GROUP
        group.mkdir(exist_ok=True)
        atexit.register(_remove_quietly, group)
        if enable:
            (group / "cgroup.subtree_control").write_text(enable)
            if "cpu" in controllers:
                try:  # optional, as in v1 (see _cpu_base): a program's tree is then one scheduling entity
                    (group / "cgroup.subtree_control").write_text("+cpu")
                except OSError:
                    pass
        return group
    except OSError:
        return None


def _cpu_base() -> Path | None:
    """The v1 `cpu` folder for run groups (optional), weighted like as many sessions as there are CPUs.

    Without it, each process a program moves to a session of its own (setsid) is a scheduling entity
    of its own (autogroups): 40 such children slowed a concurrent honest program 7x, enough to push it
    past its timeout. In a cpu group of its own, a program's whole tree is one entity, as fair as
    today's one session per program."""
    own = _own("cpu")
    if own is None or not (ROOT / "cpu").is_dir():
        return None
    group = _try_base(ROOT / "cpu" / own, None)
    if group is not None:
        try:
            _write(group / "cpu.shares", str(1024 * max(1, os.cpu_count() or 1)))
        except OSError:
            pass
    return group


@functools.cache
def mode() -> tuple[CgroupMode, tuple[Path, ...]]:
    """Which cgroup interface this host offers for programs, and the parent folder(s) of run groups."""
    v2 = _v2_base()
    if v2 is not None and (group := _try_base(v2, "+memory +pids")) is not None:
        return "v2", (group,)
    memory, pids = _own("memory"), _own("pids")
    if memory is not None and pids is not None:
        mem = _try_base(ROOT / "memory" / memory, None)
        pid = _try_base(ROOT / "pids" / pids, None)
        if mem is not None and pid is not None:
            cpu = _cpu_base()
            return "v1", (mem, pid, *((cpu,) if cpu is not None else ()))
    log.warning("csp.sandbox: no cgroup can be made here (needs root or a delegated cgroup): memory and "
                "process limits are per process only (rlimits), so a program's children together may exceed them")
    return "none", ()


def _remove_quietly(folder: Path) -> None:
    try:
        folder.rmdir()
    except OSError:
        pass


def _write(path: Path, value: str) -> None:
    with open(path, "w") as handle:
        handle.write(value)


def _read(path: Path) -> str:
    try:
        return path.read_text()
    except OSError:
        return ""


def _counter(text: str, key: str) -> int:
    for line in text.splitlines():
        name, _, value = line.partition(" ")
        if name == key:
            return int(value)
    return 0


@dataclass
class Usage:
    """What the kernel counted for one run group."""

    peak_bytes: int
    oom_kills: int
    pids_refused: int


class RunGroup:
    """The cgroup(s) of one program: limits set before it starts, counters read after, removed at the end."""

    def __init__(self, memory_bytes: int, max_pids: int):
        self.mode, parents = mode()
        name = f"run-{next(_ids)}"
        self.dirs = [parent / name for parent in parents]
        for folder in self.dirs:
            folder.mkdir()
        try:
            if self.mode == "v2":
                group = self.dirs[0]
                _write(group / "memory.max", str(memory_bytes))
                if (group / "memory.swap.max").exists():
                    _write(group / "memory.swap.max", "0")
                _write(group / "pids.max", str(max_pids))
            else:
                mem, pid = self.dirs[:2]  # a third folder, when there, is the cpu group (nothing to set)
                _write(mem / "memory.limit_in_bytes", str(memory_bytes))
                if (mem / "memory.memsw.limit_in_bytes").exists():
                    _write(mem / "memory.memsw.limit_in_bytes", str(memory_bytes))  # no escape into swap
                _write(pid / "pids.max", str(max_pids))
        except OSError:
            self.remove()
            raise

    @property
    def procs_files(self) -> list[str]:
        """Files a process writes its pid to, to join (the spawner does this before exec)."""
        return [str(folder / "cgroup.procs") for folder in self.dirs]

    def usage(self) -> Usage:
        if self.mode == "v2":
            group = self.dirs[0]
            peak = _read(group / "memory.peak").strip()
            return Usage(int(peak) if peak.isdigit() else 0, _counter(_read(group / "memory.events"), "oom_kill"),
                         _counter(_read(group / "pids.events"), "max"))
        mem, pid = self.dirs[:2]
        peak = _read(mem / "memory.max_usage_in_bytes").strip()
        return Usage(int(peak) if peak.isdigit() else 0, _counter(_read(mem / "memory.oom_control"), "oom_kill"),
                     _counter(_read(pid / "pids.events"), "max"))

    def pids(self) -> list[int]:
        found: set[int] = set()
        for folder in self.dirs:
            found |= {int(p) for p in _read(folder / "cgroup.procs").split()}
        return sorted(found)

    def kill(self, limit_s: float = 2.0) -> None:
        """SIGKILL every process in the group until none is left (bounded wait)."""
        if self.mode == "v2" and (self.dirs[0] / "cgroup.kill").exists():
            try:
                _write(self.dirs[0] / "cgroup.kill", "1")
            except OSError:
                pass
        end = time.monotonic() + limit_s
        while (pids := self.pids()) and time.monotonic() < end:
            for pid in pids:
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            time.sleep(0.002)

    def remove(self, limit_s: float = 2.0) -> None:
        """Remove the group folders (processes still exiting make rmdir busy for a moment)."""
        end = time.monotonic() + limit_s
        for folder in self.dirs:
            while True:
                try:
                    folder.rmdir()
                    break
                except FileNotFoundError:
                    break
                except OSError:
                    if time.monotonic() > end:
                        log.warning("csp.sandbox: could not remove %s", folder)
                        break
                    self.kill(0.2)
                    time.sleep(0.002)
