"""Choose the isolation mechanism once per process and build the command line for a run."""

from __future__ import annotations

import atexit
import functools
import logging
import os
import pwd
import resource
import secrets
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from csp.errors import UsageError
from csp.sandbox import seccomp, site
from csp.sandbox.models import Isolation, SandboxConfig, UnsafeMode
from csp.sandbox.spawner import SPAWNER

log = logging.getLogger("csp.sandbox")


class UnsafeSandbox(UsageError):
    """Generated programs would run in a mode that leaves the harness open, and nobody opted into it by name."""

WORKDIR = "/tmp/work"  # the program's cwd and HOME inside bubblewrap
# A fresh uid per run (as root): leftovers of a killed run still being torn down cannot eat the next
# run's process limit. Drawn at random from 2^30 uids: a base per host process (pid % 4096) gave two
# evaluations whose pids differ by a multiple of 4096 the same uids at the same time, and a program of
# one could then read the other's /proc (memory included) in the subprocess mode.
_UID_FIRST, _UID_COUNT = 1_000_000, 1 << 30


def _fresh_uid() -> int:
    return _UID_FIRST + secrets.randbelow(_UID_COUNT)


STATUS_FD = 3  # the supervisor's report (see _supervisor.py)
SECCOMP_FD = 4  # the BPF filter, read by bubblewrap or by the supervisor
_FIRST_FILE_FD = 10  # the program's files, for bubblewrap's --file
SUPERVISOR = Path(__file__).with_name("_supervisor.py").read_text()


@dataclass
class Launch:
    """Everything the spawner needs for one run, plus what to clean up afterwards."""

    argv: list[str]
    env: dict[str, str]
    cwd: str | None
    fds: dict[int, int] = field(default_factory=dict)  # target fd in the child -> our fd (closed after spawn)
    limits: list[tuple[int, int, int]] = field(default_factory=list)
    setup: dict = field(default_factory=dict)  # what the spawner's child does as root before exec
    host_dir: str | None = None  # fallback backends only: a host temp dir removed after the run
    uid: int | None = None  # the program's own uid, when started as root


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
                "csp.sandbox: using 'unshare' (no network, own pid and IPC namespaces)"
                + (", as root: another uid, only the host's system runtime in view, a private bounded /tmp. "
                   if os.geteuid() == 0 else " but the host filesystem stays visible to the program, and writable. ")
                + " ".join(reasons)
            )
            return "unshare"
        reasons.append(f"unshare unusable ({why})")
    _warn(
        "csp.sandbox: NO ISOLATION of processes - generated programs run as plain subprocesses (seccomp, cgroup or "
        "rlimits" + (", another uid, no network, own IPC, only the host's system runtime in view, a private bounded "
                     "/tmp; they can list the host's processes). " if os.geteuid() == 0 else
                     "); they can use the network, read the host's files and write your files. ") + " ".join(reasons)
    )
    return "subprocess"


def choose_again() -> None:
    """Forget the chosen mechanism, so the next run probes again (after CSP_SANDBOX changes, as tests do)."""
    _choose.cache_clear()


def _namespace_flags(own_net: bool = True) -> list[str]:
    # No user namespace when root: the program is then dropped to a fresh uid so RLIMIT_NPROC applies.
    user = [] if os.geteuid() == 0 else ["--unshare-user"]
    net = ["--unshare-net"] if own_net else []  # else the spawner's child joined one of its network namespaces
    return [*user, *net, "--unshare-pid", "--unshare-ipc", "--unshare-uts", "--unshare-cgroup-try",
            "--die-with-parent", "--new-session", "--as-pid-1"]


def scrubbed_env(home: str, venv_bin: str, extra: dict[str, str] | None = None) -> dict[str, str]:
    """The whole environment a program sees: no keys, tokens or user settings."""
    return {
        "PATH": f"{venv_bin}:/usr/local/bin:/usr/bin:/bin",
        "LANG": "C.UTF-8",
        "LC_ALL": "C.UTF-8",
        "HOME": home,
        "TMPDIR": "/tmp" if home == WORKDIR else home,
        "PYTHONHASHSEED": "0",
        # One thread per library: concurrency is bounded by the slot pool, not by BLAS.
        "OMP_NUM_THREADS": "1",
        "OPENBLAS_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
        "MPLBACKEND": "Agg",
        **(extra or {}),
    }


# Top-level folders the fallbacks keep: the system runtime. Every other one is hidden behind an empty
# tmpfs (a pathname socket of a host service anywhere in it is then out of reach; a network namespace
# does not cover those); /etc and /dev are rebuilt from a few entries; /tmp is the run's own.
_KEPT_TOP = {"usr", "bin", "sbin", "lib", "lib32", "lib64", "libx32", "proc", "sys"}
_SYSTEM = {Path(p) for p in ("/", "/usr", "/bin", "/sbin", "/lib", "/lib64", "/etc", "/proc", "/sys", "/dev")}
# The private scratch folders of a fallback run: one tmpfs bounded in bytes and inodes, shown at each.
SCRATCH = {"/tmp": "tmp", "/var/tmp": "vartmp", "/dev/shm": "shm"}
ETC_KEPT = ("ld.so.cache", "ld.so.conf", "ld.so.conf.d", "localtime", "alternatives")
DEVICES = ("null", "zero", "full", "random", "urandom")


def _homes() -> list[Path]:
    homes = {Path(pwd.getpwuid(os.getuid()).pw_dir), Path("/root")}
    if os.environ.get("HOME"):
        homes.add(Path(os.environ["HOME"]))
    if Path("/home").is_dir():
        homes.add(Path("/home"))
    return [h for h in homes if h.is_dir() and h != Path("/")]


def _benchmark_dirs() -> list[Path]:
    """The checkout (instances with stored references, sources, outputs/, multirun/, .git), the folder
    beside it (the published data lives at ../shared) and the harness's cwd: hidden in the fallbacks."""
    found = [Path.cwd()]
    checkout = Path(__file__).resolve().parents[2]
    if (checkout / "pyproject.toml").exists():
        found += [checkout, checkout.parent]
    # Never a system folder or a scratch folder itself (/tmp as cwd: it becomes the private /tmp anyway).
    return [d for d in found if d.is_dir() and str(d) not in SCRATCH and not any(s.is_relative_to(d) for s in _SYSTEM)]


@functools.cache
def _fallback_view() -> dict:
    """Fallbacks as root: every top-level folder but the system runtime's hidden behind an empty tmpfs,
    /etc and /dev rebuilt from a few entries, and what the program needs bound back read-only."""
    tops = [Path("/", e.name) for e in os.scandir("/") if e.is_dir(follow_symlinks=False) and e.name not in _KEPT_TOP]
    masks = [m for m in (*tops, Path("/run"), *_homes(), *_benchmark_dirs()) if m.is_dir() and str(m) not in SCRATCH]
    masks = sorted({m for m in masks if not any(m != o and m.is_relative_to(o) for o in masks)})
    needed = {site.base_prefix(), site.base_executable().parent, site.host_venv()}
    needed |= {Path(host).parent for host, _ in site.site_entries()}
    hidden = [*masks, *(Path(s) for s in SCRATCH)]
    rebinds = sorted({str(p.resolve()) for p in needed
                      if any(p.resolve().is_relative_to(m) and p.resolve() != m for m in hidden)})
    outer = [p for p in rebinds if not any(p != q and Path(p).is_relative_to(q) for q in rebinds)]
    outer += [f"/etc/{name}" for name in ETC_KEPT if os.path.exists(f"/etc/{name}")]
    # A socket (or device) left at the top level is covered by /dev/null: no host service there either.
    covered = [f"/{e.name}" for e in os.scandir("/") if not e.is_dir(follow_symlinks=False)
               and not e.is_file(follow_symlinks=False) and not e.is_symlink()]
    return {"masks": [str(m) for m in masks], "rebinds": outer, "covered": covered,
            "devices": [f"/dev/{name}" for name in DEVICES if os.path.exists(f"/dev/{name}")]}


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


def rlimits(cfg: SandboxConfig, cgroup: bool) -> list[tuple[int, int, int]]:
    """(resource, soft, hard) limits set in the launched process just before exec."""
    cpu = cfg.cpu_limit() + 1  # a backstop: the supervisor kills the program at cpu_seconds() exactly
    # With a cgroup the kernel bounds the whole tree; the per-process limits then only back it up
    # (an address-space limit would turn memory use into MemoryError instead of a counted kill).
    nproc = cfg.max_processes + (16 if cgroup else 0)
    if os.geteuid() != 0:
        # RLIMIT_NPROC counts all of the user's processes: allow the ones already running.
        nproc += len(_processes(os.getuid()))
    mem = resource.RLIM_INFINITY if cgroup else cfg.memory_mb << 20
    fsize = cfg.max_file_mb << 20
    # Soft = hard for CPU: the kernel then kills with SIGKILL at the limit.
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


def _supervisor(python: str, cfg: SandboxConfig, uid: int | None, bpf_in_child: bool, reaper: bool) -> list[str]:
    uid_arg = -1 if uid is None else uid
    return [python, "-s", "-B", "-c", SUPERVISOR, str(STATUS_FD), str(uid_arg),
            str(SECCOMP_FD if bpf_in_child else -1), "1" if reaper else "0", repr(cfg.cpu_seconds())]


def _readonly_names(cfg: SandboxConfig) -> list[tuple[str, str]]:
    names: dict[str, str] = {}
    for path in cfg.readonly_paths:
        host = Path(path).resolve()
        if not host.exists():
            raise ValueError(f"sandbox read-only path does not exist: {path}")
        if host.name in names:
            raise ValueError(f"two sandbox read-only paths share the name {host.name!r}")
        names[host.name] = str(host)
    return [(host, name) for name, host in names.items()]


def build(mode: Isolation, cfg: SandboxConfig, files: dict[str, str], status_w: int, cgroups: list[str],
          netns: int) -> Launch:
    """Command line, environment and inherited fds that run `main.py` from `files` under `mode`.

    As root the program runs in the spawner's network namespace number `netns`, which the caller holds
    for this run alone; otherwise in one bubblewrap or unshare makes."""
    uid = _fresh_uid() if os.geteuid() == 0 else None
    bpf = seccomp.bpf_fd()
    fds = {STATUS_FD: status_w, **({SECCOMP_FD: bpf} if bpf is not None else {})}
    if mode == "bwrap":
        launch = _build_bwrap(cfg, files, uid, fds, bpf is not None)
    else:
        launch = _build_fallback(mode, cfg, files, uid, fds, bpf is not None)
    launch.setup["cgroups"] = cgroups
    if os.geteuid() == 0:
        launch.setup["netns"] = netns
    launch.limits = rlimits(cfg, bool(cgroups))
    return launch


def _build_fallback(mode: Isolation, cfg: SandboxConfig, files: dict[str, str], uid: int | None,
                    fds: dict[int, int], has_bpf: bool) -> Launch:
    host_dir = tempfile.mkdtemp(prefix="csp-sandbox-")
    for name, text in files.items():
        target = Path(host_dir, _safe_name(name))
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(text)
    if uid is not None:
        for folder, dirs, names in os.walk(host_dir):
            for entry in [folder, *(os.path.join(folder, n) for n in dirs + names)]:
                os.chown(entry, uid, uid)
    venv = site.host_venv()
    prefix = ["unshare", "--net", "--pid", "--ipc", "--fork", "--kill-child", "--mount-proc"] if mode == "unshare" else []
    if prefix and os.geteuid() != 0:
        prefix[1:1] = ["--user", "--map-root-user"]
    readonly = _readonly_names(cfg)
    extra: dict[str, str] = {}
    if readonly:
        # A folder of links named like the read-only paths, so only they are importable (putting their
        # parent folder on PYTHONPATH made the checkout, and so `import csp`, importable). Made after
        # the chown above, which would follow the links.
        links = Path(host_dir, ".readonly")
        links.mkdir(mode=0o755)
        for host, name in readonly:
            (links / name).symlink_to(host)
        extra["PYTHONPATH"] = str(links)
    argv = [*prefix, *_supervisor(str(venv / "bin" / "python"), cfg, uid, has_bpf, reaper=True)]
    if os.geteuid() != 0:
        return Launch(argv, scrubbed_env(host_dir, str(venv / "bin"), extra), host_dir, fds,
                      host_dir=host_dir, uid=uid)
    view = _fallback_view()
    # The run's files are copied into WORKDIR on its own bounded tmpfs (wherever the harness's temp dir
    # is); read-only paths come back from under the masks.
    ro = sorted({h for h, _ in readonly} | set(view["rebinds"]))
    if readonly:
        extra["PYTHONPATH"] = f"{WORKDIR}/.readonly"
    setup = {"view": {**view, "rebinds": ro, "workdir": {"from": host_dir, "uid": uid},
                      "scratch": {"at": _mountpoint(), "size": cfg.disk_mb << 20, "inodes": cfg.max_files,
                                  "shown": SCRATCH}}}
    return Launch(argv, scrubbed_env(WORKDIR, str(venv / "bin"), extra), WORKDIR, fds, setup=setup,
                  host_dir=host_dir, uid=uid)


@functools.cache
def _mountpoint() -> str:
    """An empty host folder each run's tmpfs is mounted on, in the run's own mount namespace only."""
    folder = tempfile.mkdtemp(prefix="csp-sandbox-mnt-")
    atexit.register(shutil.rmtree, folder, True)
    return folder


def _dirs(argv: list[str], made: set[str], path: str, mode: str = "0755") -> None:
    """--dir every missing parent of `path` (bubblewrap would make them 0700: the program must traverse them)."""
    for parent in reversed(Path(path).parents):
        if str(parent) not in made and str(parent) != "/":
            made.add(str(parent))
            argv += ["--perms", mode, "--dir", str(parent)]


@functools.cache
def _system_binds() -> tuple[str, ...]:
    """The system runtime, read-only: /usr (without the host's own /usr/local) and the merged-/usr links."""
    argv = ["--ro-bind", "/usr", "/usr"]
    if os.path.isdir("/usr/local"):
        argv += ["--perms", "0755", "--size", str(1 << 16), "--tmpfs", "/usr/local"]  # local tools and installs
    for top in ("/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"):
        if os.path.islink(top):
            argv += ["--symlink", os.readlink(top), top]
        elif os.path.isdir(top):
            argv += ["--ro-bind", top, top]
    return tuple(argv)


@functools.cache
def _view() -> tuple[tuple[tuple[str, str, str], ...], str, dict[str, str]]:
    """What programs see under /opt and /etc, as (kind, host, inner) entries; the venv's python; extra env.

    /etc holds only the dynamic loader's cache and the time zone. /opt holds the base interpreter
    (when it lives outside /usr), with its own site-packages hidden, and the programs' venv."""
    entries: list[tuple[str, str, str]] = [("dir", "", "/etc"), ("dir", "", "/opt")]
    for name in ("ld.so.cache", "ld.so.conf", "ld.so.conf.d", "localtime", "alternatives"):
        if os.path.exists(f"/etc/{name}"):
            entries.append(("bind", os.path.realpath(f"/etc/{name}"), f"/etc/{name}"))
    exe = site.base_executable()
    env: dict[str, str] = {}
    if exe.is_relative_to("/usr") and not exe.is_relative_to("/usr/local"):
        inner_exe = str(exe)  # the distribution's interpreter: /usr already shows it
    else:
        inner = site.INNER_PREFIX
        inner_exe = f"{inner}/bin/{exe.name}"
        stdlib = f"{inner}/lib/{site.VERSION}"
        entries += [("bind", str(exe), inner_exe), ("bind", str(site.stdlib_dir()), stdlib)]
        if (site.stdlib_dir() / "site-packages").is_dir():
            entries.append(("hide", "", f"{stdlib}/site-packages"))  # the base install's own packages
        libs = site.shared_libraries()
        entries += [("bind", str(lib), f"{inner}/lib/{lib.name}") for lib in libs]
        if libs:
            env["LD_LIBRARY_PATH"] = f"{inner}/lib"  # the binary's RUNPATH names the host prefix
    venv = site.INNER_VENV
    entries.append(("dir", "", site.INNER_SITE))
    entries += [("symlink", inner_exe, f"{venv}/bin/{name}") for name in ("python", "python3", site.VERSION)]
    entries.append(("file", site.pyvenv_cfg(str(Path(inner_exe).parent)), f"{venv}/pyvenv.cfg"))
    entries += [("bind", host, f"{site.INNER_SITE}/{name}") for host, name in site.site_entries()]
    return tuple(entries), f"{venv}/bin/python", env


def _view_args(entries: tuple[tuple[str, str, str], ...], fds: dict[int, int], next_fd: int) -> tuple[list[str], int]:
    """The same tree as bubblewrap options, one per entry (without root no view can be prepared)."""
    argv: list[str] = []
    made: set[str] = set()
    for kind, host, inner in entries:
        _dirs(argv, made, inner)
        if kind == "dir":
            if inner not in made:
                made.add(inner)
                argv += ["--perms", "0755", "--dir", inner]
        elif kind == "symlink":
            argv += ["--symlink", host, inner]
        elif kind == "file":
            fds[next_fd] = _memfd("view-file", host.encode())
            argv += ["--perms", "0644", "--ro-bind-data", str(next_fd), inner]
            next_fd += 1
        elif kind == "hide":
            argv += ["--perms", "0755", "--tmpfs", inner]
        else:
            argv += ["--ro-bind", host, inner]
    return argv, next_fd


_view_lock = threading.Lock()
_view_folder: list[str] = []


def _prepared_view() -> str:
    """The view, built once per spawner in its mount namespace: bubblewrap then binds two folders."""
    with _view_lock:  # concurrent first runs must all name the one folder the spawner builds
        if not _view_folder:
            folder = tempfile.mkdtemp(prefix="csp-sandbox-view-")
            atexit.register(shutil.rmtree, folder, True)  # empty on the host: the tree is in the spawner's namespace
            SPAWNER.set_view(folder, list(_view()[0]))
            _view_folder.append(folder)
        return _view_folder[0]


def _build_bwrap(cfg: SandboxConfig, files: dict[str, str], uid: int | None, fds: dict[int, int],
                 has_bpf: bool) -> Launch:
    entries, python, env = _view()
    argv = ["bwrap", *_namespace_flags(own_net=os.geteuid() != 0), *_system_binds(), "--dev", "/dev", "--proc", "/proc"]
    setup: dict = {}
    target = _FIRST_FILE_FD
    if os.geteuid() == 0:
        view = _prepared_view()
        argv += ["--ro-bind", f"{view}/opt", "/opt", "--ro-bind", f"{view}/etc", "/etc"]
        # One tmpfs for /tmp and /dev/shm, bounded in bytes and in inodes; bubblewrap has no inode option,
        # so the spawner's child mounts it in a mount namespace of its own.
        at = _mountpoint()
        setup["tmpfs"] = {"at": at, "size": cfg.disk_mb << 20, "inodes": cfg.max_files,
                          "uid": uid if uid is not None else 0}
        argv += ["--bind", f"{at}/tmp", "/tmp", "--bind", f"{at}/shm", "/dev/shm"]
    else:
        view_args, target = _view_args(entries, fds, target)
        size = str(cfg.disk_mb << 20)
        argv += [*view_args, "--perms", "1777", "--size", size, "--tmpfs", "/tmp",
                 "--perms", "1777", "--size", size, "--tmpfs", "/dev/shm", "--perms", "0777", "--dir", WORKDIR]
        _warn_once("csp.sandbox: not root, so the writable /tmp has a size but no inode limit")
    readonly = _readonly_names(cfg)
    if readonly:
        argv += ["--perms", "0755", "--dir", site.INNER_READONLY]
        for host, name in readonly:
            argv += ["--ro-bind", host, f"{site.INNER_READONLY}/{name}"]
        env = {**env, "PYTHONPATH": site.INNER_READONLY}
    made: set[str] = set()
    for name, text in files.items():
        for parent in reversed(Path(_safe_name(name)).parents[:-1]):
            if str(parent) not in made:
                made.add(str(parent))
                argv += ["--perms", "0777", "--dir", f"{WORKDIR}/{parent}"]
        fds[target] = _memfd(name.replace("/", "_"), text.encode())
        argv += ["--perms", "0666", "--file", str(target), f"{WORKDIR}/{_safe_name(name)}"]
        target += 1
    argv += ["--chdir", WORKDIR]
    if has_bpf:
        argv += ["--seccomp", str(SECCOMP_FD)]
    if uid is not None:
        # CAP_KILL: the supervisor kills the program (another uid) at its CPU limit; it is lost with the uid change.
        argv += ["--cap-add", "CAP_SETUID", "--cap-add", "CAP_SETGID", "--cap-add", "CAP_KILL"]
    argv += ["--", *_supervisor(python, cfg, uid, False, reaper=False)]
    return Launch(argv, scrubbed_env(WORKDIR, str(Path(python).parent), env), None, fds, setup=setup, uid=uid)


_warned: set[str] = set()


def _warn_once(message: str) -> None:
    if message not in _warned:
        _warned.add(message)
        _warn(message)


_allowed_unsafe: list[str | None] = [os.environ.get("CSP_SANDBOX_ALLOW_UNSAFE") or None]


def allow_unsafe_mode(mode: UnsafeMode | None) -> None:
    """Let generated programs run under `mode` even where it leaves the harness open (see `unsafe_reason`).

    The run's `sandbox.allow_unsafe_mode`, or CSP_SANDBOX_ALLOW_UNSAFE; None takes the consent back."""
    if mode not in (None, "unshare", "subprocess"):
        raise UnsafeSandbox(f"sandbox.allow_unsafe_mode must be unshare, subprocess or null, not {mode!r}")
    _allowed_unsafe[0] = mode


def unsafe_reason(mode: Isolation, euid: int) -> str | None:
    """Why `mode` cannot keep programs away from the harness for a harness of uid `euid`, or None when it can.

    As root every mode runs programs under a fresh uid with the host hidden (the fallbacks build their
    own file system, see _fallback_view); bubblewrap needs no root for that. Without root the fallbacks
    run programs under the harness's own uid, with the host's file system (and its unix sockets) in view."""
    if mode == "bwrap" or euid == 0:
        return None
    if mode == "unshare":
        return ("programs run as your uid with your files writable and every unix socket of the host "
                "(ssh or docker agents included) reachable")
    return ("programs run as your uid beside the harness: they can read its memory and environment (API keys) "
            "in /proc, signal it, reach your files and the network")


def checked_mode() -> Isolation:
    """The mode programs run under, refusing (UnsafeSandbox, one line) an unsafe one not opted into by name."""
    mode = isolation_mode()
    reason = unsafe_reason(mode, os.geteuid())
    if reason is None:
        return mode
    if _allowed_unsafe[0] != mode:
        raise UnsafeSandbox(f"csp.sandbox refuses to run generated programs under '{mode}' here: {reason}; "
                            f"install bubblewrap (or run as root), or accept it with sandbox.allow_unsafe_mode={mode}")
    _warn_once(f"csp.sandbox: UNSAFE MODE '{mode}' accepted by sandbox.allow_unsafe_mode: {reason}; "
               f"every result is labelled {mode}+unsafe")
    return mode


def isolation_label() -> str:
    """The isolation programs get here, as results record it: backend, 'unsafe' when it is one opted into,
    seccomp, cgroup (e.g. bwrap+seccomp+cgroup-v1, subprocess+unsafe+seccomp+cgroup-none)."""
    from csp.sandbox import cgroups

    mode = isolation_mode()
    parts: list[str] = [mode]
    if unsafe_reason(mode, os.geteuid()) is not None:
        parts.append("unsafe")
    if seccomp.bpf() is not None:
        parts.append("seccomp")
    parts.append(f"cgroup-{cgroups.mode()[0]}")
    return "+".join(parts)
