"""Choose the isolation mechanism once per process and build the command line for a run."""

from __future__ import annotations

import functools
import itertools
import logging
import os
import pwd
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import csp
from csp.sandbox.models import Isolation, SandboxConfig

log = logging.getLogger("csp.sandbox")

WORKDIR = "/tmp/work"  # the program's cwd and HOME inside bubblewrap
# A fresh uid per run (as root): leftovers of a killed run still being torn down cannot eat the next
# run's process limit. The base differs per host process so concurrent evaluations rarely collide.
_UID_BASE = 1_000_000 + (os.getpid() % 4096) * 65536
_uids = itertools.count()


@dataclass
class Launch:
    """Everything Popen needs for one run, plus what to clean up afterwards."""

    argv: list[str]
    env: dict[str, str]
    cwd: str | None
    pass_fds: list[int] = field(default_factory=list)
    limits: list[tuple[int, int, int]] = field(default_factory=list)
    host_dir: str | None = None  # fallback backends only: a host temp dir removed after the run
    uid: int | None = None  # the program's own uid, when started as root under bwrap


def _probe(argv: list[str]) -> str | None:
    """None when the command runs cleanly, else a one-line reason."""
    try:
        done = subprocess.run(argv, capture_output=True, timeout=10, env={"PATH": "/usr/bin:/bin"})
    except (OSError, subprocess.TimeoutExpired) as error:
        return str(error)
    return None if done.returncode == 0 else (done.stderr.decode(errors="replace").strip() or "failed")


def _warn(message: str) -> None:
    log.warning(message)
    print(f"WARNING: {message}", file=sys.stderr)


_choosing = threading.Lock()


def isolation_mode() -> Isolation:
    """The strongest mechanism that works here (override with CSP_SANDBOX=bwrap|unshare|subprocess)."""
    with _choosing:  # concurrent first runs probe (and warn) once
        return _choose()


@functools.cache
def _choose() -> Isolation:
    forced = os.environ.get("CSP_SANDBOX", "").strip().lower()
    reasons: list[str] = []
    if forced in {"", "bwrap"}:
        bwrap = shutil.which("bwrap")
        why = _probe([bwrap, *_namespace_flags(), "--ro-bind", "/", "/", "true"]) if bwrap else "bwrap not found"
        if why is None:
            if os.geteuid() == 0 and not shutil.which("setpriv"):
                _warn("csp.sandbox: running as root without setpriv; the process-count limit is not enforced")
            return "bwrap"
        reasons.append(f"bubblewrap unusable ({why}; install the Debian package 'bubblewrap')")
    if forced in {"", "bwrap", "unshare"}:
        unshare = shutil.which("unshare")
        flags = ["--user", "--map-root-user"] if os.geteuid() else []
        why = _probe([unshare, *flags, "--net", "true"]) if unshare else "unshare not found"
        if why is None:
            _warn(
                "csp.sandbox: using 'unshare' (no network, own pid namespace, rlimits) but the host "
                "filesystem stays visible and writable to the program. " + " ".join(reasons)
            )
            return "unshare"
        reasons.append(f"unshare unusable ({why})")
    _warn(
        "csp.sandbox: NO ISOLATION - generated programs run as plain subprocesses with rlimits only; "
        "they can use the network and write your files. " + " ".join(reasons)
    )
    return "subprocess"


isolation_mode.cache_clear = _choose.cache_clear  # type: ignore[attr-defined]  # re-choose (tests)


def _namespace_flags() -> list[str]:
    # No user namespace when root: the program is then dropped to a fresh uid so RLIMIT_NPROC applies.
    user = [] if os.geteuid() == 0 else ["--unshare-user"]
    return [*user, "--unshare-net", "--unshare-pid", "--unshare-ipc", "--unshare-uts", "--unshare-cgroup-try",
            "--die-with-parent", "--new-session", "--as-pid-1"]


def scrubbed_env(home: str) -> dict[str, str]:
    """The whole environment a program sees: no keys, tokens or user settings."""
    venv_bin = str(Path(sys.executable).parent)
    return {
        "PATH": f"{venv_bin}:/usr/local/bin:/usr/bin:/bin",
        "LANG": "C.UTF-8",
        "LC_ALL": "C.UTF-8",
        "HOME": home,
        "TMPDIR": "/tmp" if home == WORKDIR else home,
        "PYTHONHASHSEED": "0",
        "PYTHONPATH": str(Path(csp.__file__).resolve().parent.parent),
        # One thread per library: concurrency is bounded by the slot pool, not by BLAS.
        "OMP_NUM_THREADS": "1",
        "OPENBLAS_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
        "MPLBACKEND": "Agg",
    }


def _homes() -> list[Path]:
    homes = {Path(pwd.getpwuid(os.getuid()).pw_dir)}
    if os.environ.get("HOME"):
        homes.add(Path(os.environ["HOME"]))
    return [h for h in homes if h.is_dir() and h != Path("/")]


@functools.cache
def _masks_and_rebinds() -> tuple[tuple[str, ...], tuple[str, ...]]:
    """Directories hidden behind empty tmpfs, and interpreter/checkout paths under them bound back."""
    masks = [Path("/run"), Path("/var/tmp"), *_homes()]
    needed = {Path(sys.prefix), Path(sys.base_prefix), Path(os.path.realpath(sys.executable)).parent,
              Path(csp.__file__).resolve().parent.parent}
    needed |= {Path(p).resolve() for p in sys.path if p and Path(p).is_dir()}
    hidden = [*masks, Path("/tmp")]
    rebinds = sorted({str(p) for p in needed if any(p.is_relative_to(m) and p != m for m in hidden)})
    outer = [p for p in rebinds if not any(p != q and Path(p).is_relative_to(q) for q in rebinds)]
    return tuple(str(m) for m in masks if m.is_dir()), tuple(outer)


def _memfd(name: str, data: bytes) -> int:
    fd = os.memfd_create(name, 0)  # not CLOEXEC-free by default; pass_fds makes it inheritable
    os.write(fd, data)
    os.lseek(fd, 0, os.SEEK_SET)
    return fd


def _safe_name(name: str) -> str:
    path = Path(name)
    if path.is_absolute() or ".." in path.parts or not path.parts:
        raise ValueError(f"sandbox file name must be relative and inside the work dir: {name!r}")
    return str(path)


def rlimits(cfg: SandboxConfig) -> list[tuple[int, int, int]]:
    """(resource, soft, hard) limits set in the launched process just before exec."""
    cpu = cfg.cpu_limit()
    nproc = cfg.max_processes
    if os.geteuid() != 0:
        # RLIMIT_NPROC counts all of the user's processes: allow the ones already running.
        nproc += len(_processes(os.getuid()))
    mem = cfg.memory_mb << 20
    fsize = cfg.max_file_mb << 20
    # Soft = hard for CPU: the program is pid 1 of its namespace under bwrap and would ignore SIGXCPU.
    return [(resource.RLIMIT_CPU, cpu, cpu), (resource.RLIMIT_AS, mem, mem), (resource.RLIMIT_NPROC, nproc, nproc),
            (resource.RLIMIT_NOFILE, cfg.max_open_files, cfg.max_open_files),
            (resource.RLIMIT_FSIZE, fsize, fsize), (resource.RLIMIT_CORE, 0, 0)]


def kill_uid(uid: int, limit_s: float = 2.0) -> None:
    """SIGKILL every process of the run's own `uid` until none is left (bounded wait)."""
    end = time.monotonic() + limit_s
    while (pids := [p for p in _processes(uid) if _alive(p)]) and time.monotonic() < end:
        for pid in pids:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(0.005)


def _alive(pid: int) -> bool:
    # Zombies reparented to the host's init are already dead; only their reaping is pending.
    try:
        with open(f"/proc/{pid}/stat", "rb") as stat:
            return stat.read().rpartition(b")")[2].split()[0] != b"Z"
    except OSError:
        return False


def _processes(uid: int) -> list[int]:
    found = []
    for entry in os.scandir("/proc"):
        if entry.name.isdigit():
            try:
                if entry.stat().st_uid == uid:
                    found.append(int(entry.name))
            except OSError:
                pass
    return found


def build(mode: Isolation, cfg: SandboxConfig, files: dict[str, str]) -> Launch:
    """Command line, environment and inherited fds that run `main.py` from `files` under `mode`."""
    python = [sys.executable, "-s", "-B", "main.py"]
    if mode == "bwrap":
        return _build_bwrap(cfg, files, python)
    host_dir = tempfile.mkdtemp(prefix="csp-sandbox-")
    for name, text in files.items():
        target = Path(host_dir, _safe_name(name))
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(text)
    prefix = ["unshare", "--net", "--pid", "--fork", "--kill-child"] if mode == "unshare" else []
    if prefix and os.geteuid() != 0:
        prefix[1:1] = ["--user", "--map-root-user"]
    return Launch([*prefix, *python], scrubbed_env(host_dir), host_dir, limits=rlimits(cfg), host_dir=host_dir)


def _build_bwrap(cfg: SandboxConfig, files: dict[str, str], python: list[str]) -> Launch:
    masks, rebinds = _masks_and_rebinds()
    argv = ["bwrap", *_namespace_flags(), "--ro-bind", "/", "/", "--dev", "/dev",
            "--proc", "/proc", "--perms", "1777", "--size", str(cfg.disk_mb << 20), "--tmpfs", "/tmp"]
    for mask in masks:
        argv += ["--perms", "0755", "--tmpfs", mask]
    made: set[str] = set()
    for path in rebinds:
        # Directories bwrap creates on the way are 0700 by default: the program's uid must traverse them.
        for parent in reversed(Path(path).parents):
            if any(parent.is_relative_to(m) and parent != Path(m) for m in (*masks, "/tmp")) and str(parent) not in made:
                made.add(str(parent))
                argv += ["--perms", "0755", "--dir", str(parent)]
        argv += ["--ro-bind", path, path]
    argv += ["--perms", "0777", "--dir", WORKDIR, "--chdir", WORKDIR]
    fds: list[int] = []
    for name, text in files.items():
        for parent in reversed(Path(_safe_name(name)).parents[:-1]):
            if str(parent) not in made:
                made.add(str(parent))
                argv += ["--perms", "0777", "--dir", f"{WORKDIR}/{parent}"]
        fd = _memfd(name.replace("/", "_"), text.encode())
        fds.append(fd)
        argv += ["--perms", "0666", "--file", str(fd), f"{WORKDIR}/{_safe_name(name)}"]
    uid = None
    if os.geteuid() == 0 and shutil.which("setpriv"):
        uid = _UID_BASE + next(_uids) % 65536
        argv += ["--cap-add", "CAP_SETUID", "--cap-add", "CAP_SETGID", "setpriv", f"--reuid={uid}",
                 f"--regid={uid}", "--clear-groups", "--pdeathsig=KILL", "--"]
    return Launch([*argv, *python], scrubbed_env(WORKDIR), None, fds, rlimits(cfg), uid=uid)
