"""Typed boundary of the sandbox: what a run is asked to do and what it reports."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

Isolation = Literal["bwrap", "unshare", "subprocess"]
UnsafeMode = Literal["unshare", "subprocess"]


class SandboxSettings(BaseModel):
    """The `sandbox:` section of a run's config."""

    model_config = ConfigDict(extra="forbid")

    allow_unsafe_mode: UnsafeMode | None = Field(
        None, description="run generated programs under this weaker mode even where it leaves the harness open "
        "(a non-root harness without bubblewrap); every result is then labelled '<mode>+unsafe'")


class SandboxConfig(BaseModel):
    """Limits for one run; defaults follow the paper (50 s wall clock)."""

    timeout_s: float = Field(50.0, gt=0)
    memory_mb: int = Field(2048, gt=0, description="memory of the whole process tree (cgroup), else per process")
    cpu_s: float | None = Field(None, gt=0, description="CPU-time limit; None means timeout_s + 1")
    max_processes: int = Field(64, gt=0, description="processes and threads of the whole tree (cgroup)")
    max_open_files: int = Field(256, gt=0)
    max_file_mb: int = Field(64, gt=0, description="largest single file the program may write")
    disk_mb: int = Field(256, gt=0, description="size of the private writable /tmp and /dev/shm (bwrap only)")
    max_files: int = Field(16384, gt=0, description="inodes of the private /tmp and /dev/shm (bwrap as root)")
    readonly_paths: list[Path] = Field(
        default_factory=list,
        description="host files or folders shown read-only at /readonly/<name>, which is on sys.path; "
                    "the default shows none (nothing of the benchmark may be visible)")
    output_cap_bytes: int = Field(1 << 20, gt=0, description="kept bytes of stdout and of stderr")
    max_output_mb: int = Field(64, gt=0, description="total output after which the run is killed")

    def cpu_seconds(self) -> float:
        """CPU seconds the program itself gets (its children each have their own RLIMIT_CPU)."""
        return self.cpu_s if self.cpu_s is not None else self.timeout_s + 1

    def cpu_limit(self) -> int:
        """cpu_seconds() rounded up to whole seconds (rlimits are integral)."""
        return max(1, int(-(-self.cpu_seconds() // 1)))


class Execution(BaseModel):
    """Outcome of one sandboxed program."""

    stdout: str
    stderr: str
    exit_code: int | None = Field(description="exit status; -N when killed by signal N (the supervisor's wait status)")
    timed_out: bool = False
    killed_reason: str | None = Field(
        None, description="None, 'timeout', 'output' (we killed it), 'cpu' (RLIMIT_CPU on the program "
        "itself), 'memory' (the program SIGKILLed with the cgroup's OOM counter up), 'processes' (the cgroup "
        "refused a fork), 'signal:N', 'launcher', 'start' or 'stopped' (a session its caller stopped)")
    wall_s: float
    cpu_s: float = Field(description="CPU seconds (user + system) of the program itself, its threads included")
    children_cpu_s: float = Field(0.0, description="CPU seconds of the child processes the program waited for")
    peak_memory_mb: float
    stdout_truncated: bool = False
    stderr_truncated: bool = False
    isolation: Isolation
    cgroup: Literal["v2", "v1", "none"] = "none"
    seccomp: bool = False

    @property
    def ok(self) -> bool:
        """True when the program ran to completion with exit status 0."""
        return self.exit_code == 0 and self.killed_reason is None
