"""Tiny process spawner run as its own small interpreter, so children's peak-memory figures are their own.

A process exec'd directly by a large parent inherits that parent's peak RSS in its rusage; children of
this small server do not. Requests arrive on the SOCK_SEQPACKET socket whose fd is argv[1], as JSON with fds attached:
{"spawn": [path, argv, env, cwd, targets, rlimits, setup]} -> {"pid": n} | {"error": s}; {"reap": pid} -> rusage;
{"view": [folder, entries]} -> {"ok": true} | {"error": s} (see build_view).

`setup` is what the child does, as root, before exec: join the run's cgroups, and in a mount namespace
of its own (so nothing is mounted on the host) mount the run's tmpfs with a size and an inode limit,
or (fallback backends) build the file system of `_fallback_root`.
"""

import ctypes
import fcntl
import json
import os
import resource
import socket
import struct
import sys

LIBC = ctypes.CDLL(None, use_errno=True)
CLONE_NEWNS, MS_NOSUID, MS_NODEV, MS_RDONLY, MS_REMOUNT, MS_BIND, MS_REC, MS_PRIVATE, MS_SLAVE = (
    0x20000, 2, 4, 1, 32, 4096, 16384, 1 << 18, 1 << 19)
CLONE_NEWIPC, CLONE_NEWNET = 0x08000000, 0x40000000
SIOCGIFFLAGS, SIOCSIFFLAGS, IFF_UP = 0x8913, 0x8914, 1

SOCK = socket.socket(fileno=int(sys.argv[1]))
SOCK.set_inheritable(False)


def _check(result: int, what: str) -> None:
    if result != 0:
        error = ctypes.get_errno()
        raise OSError(error, f"{what}: {os.strerror(error)}")


def _mount(source: str | None, target: str, fstype: str | None, flags: int, data: str | None) -> None:
    _check(LIBC.mount(source and source.encode(), target.encode(), fstype and fstype.encode(), flags,
                      data and data.encode()), f"mount {target}")


_NETNS: dict[int, int] = {}  # network namespace number -> an fd holding it


def _netns(number: int) -> int:
    """An empty network namespace with loopback up, made once per number (see isolation.NetnsPool).

    Made here rather than by bubblewrap for every program (about 4 ms each): a namespace is only ever
    handed to one program at a time, and only after everything of the one before is dead, so nothing
    but closed sockets' TIME_WAIT entries is left in it."""
    if number not in _NETNS:
        own = os.open("/proc/self/ns/net", os.O_RDONLY | os.O_CLOEXEC)
        _check(LIBC.unshare(CLONE_NEWNET), "unshare")
        try:
            with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
                flags = struct.unpack("16sh", fcntl.ioctl(probe, SIOCGIFFLAGS, struct.pack("16sh", b"lo", 0)))[1]
                fcntl.ioctl(probe, SIOCSIFFLAGS, struct.pack("16sh", b"lo", flags | IFF_UP))
            _NETNS[number] = os.open("/proc/self/ns/net", os.O_RDONLY | os.O_CLOEXEC)
        finally:
            _check(LIBC.setns(own, CLONE_NEWNET), "setns")
            os.close(own)
    return _NETNS[number]


def _prepare(setup: dict, netns: int | None) -> None:
    for procs in setup.get("cgroups", []):
        with open(procs, "w") as handle:
            handle.write(str(os.getpid()))
    if netns is not None:
        _check(LIBC.setns(netns, CLONE_NEWNET), "setns")  # bubblewrap then runs without --unshare-net
    tmpfs, view = setup.get("tmpfs"), setup.get("view")
    if not (tmpfs or view):
        return
    # Fallbacks (view): an own IPC namespace too, so SysV/POSIX IPC objects die with the run.
    _check(LIBC.unshare(CLONE_NEWNS | (CLONE_NEWIPC if view else 0)), "unshare")
    _mount(None, "/", None, MS_REC | MS_PRIVATE, None)  # nothing below propagates back to the host
    if tmpfs:
        at = tmpfs["at"]
        _mount("tmpfs", at, "tmpfs", MS_NOSUID | MS_NODEV,
               f"size={tmpfs['size']},nr_inodes={tmpfs['inodes']},mode=0755")
        for sub, mode in (("tmp", 0o1777), ("shm", 0o1777)):
            os.mkdir(f"{at}/{sub}")
            os.chmod(f"{at}/{sub}", mode)
        os.mkdir(f"{at}/tmp/work", 0o700)
        os.chown(f"{at}/tmp/work", tmpfs["uid"], tmpfs["uid"])
    if view:
        _fallback_root(view)


def _fallback_root(view: dict) -> None:
    """The fallbacks' file system, in the mount namespace just made: masks over the host, one bounded
    tmpfs shown at /tmp, /var/tmp and /dev/shm with the run's files in /tmp/work, a few devices, and
    the read-only folders the program needs bound back from under the masks."""
    scratch, work = view["scratch"], view["workdir"]
    at = scratch["at"]
    _mount("tmpfs", at, "tmpfs", MS_NOSUID | MS_NODEV,
           f"mode=0755,size={scratch['size']},nr_inodes={scratch['inodes']}")
    for sub in scratch["shown"].values():
        os.mkdir(f"{at}/{sub}")
        os.chmod(f"{at}/{sub}", 0o1777)
    _copy_tree(work["from"], f"{at}/tmp/work", work["uid"])
    # Held before the masks hide them; bound back after.
    shown = [(os.open(f"{at}/{sub}", os.O_PATH | os.O_CLOEXEC), path) for path, sub in scratch["shown"].items()]
    held = [(os.open(path, os.O_PATH | os.O_CLOEXEC), path) for path in view["rebinds"]]
    devices = [(os.open(path, os.O_PATH | os.O_CLOEXEC), path) for path in view["devices"]]
    devices += [(os.open("/dev/null", os.O_PATH | os.O_CLOEXEC), path) for path in view["covered"]]
    for mask in view["masks"]:
        _mount("tmpfs", mask, "tmpfs", MS_NOSUID | MS_NODEV, "mode=0755,size=1m,nr_inodes=4096")
    for fd, path in shown:
        _bind(fd, path, readonly=False)
    for fd, path in sorted(held, key=lambda h: h[1]):  # outer folders first
        _bind(fd, path, readonly=True)
    for fd, path in devices:
        _bind(fd, path, readonly=False)  # writes to a device node ignore a read-only mount anyway
    if os.path.isdir("/dev"):
        for name, target in (("fd", "/proc/self/fd"), ("stdin", "/proc/self/fd/0"),
                             ("stdout", "/proc/self/fd/1"), ("stderr", "/proc/self/fd/2")):
            if not os.path.lexists(f"/dev/{name}"):
                os.symlink(target, f"/dev/{name}")


def _bind(fd: int, path: str, readonly: bool) -> None:
    """Bind what `fd` (an O_PATH handle) names onto `path`, made first as a folder or an empty file."""
    if os.path.isdir(f"/proc/self/fd/{fd}"):
        os.makedirs(path, exist_ok=True)
    elif not os.path.exists(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        open(path, "w").close()
    _mount(f"/proc/self/fd/{fd}", path, None, MS_BIND | MS_REC, None)
    if readonly:
        _mount(None, path, None, MS_BIND | MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV, None)
    os.close(fd)


def _copy_tree(src: str, dst: str, uid: int) -> None:
    """The run's input files (and the links of its read-only paths) at `dst`, owned by the program's uid."""
    os.makedirs(dst, mode=0o700, exist_ok=True)
    os.chown(dst, uid, uid)
    for entry in os.scandir(src):
        source, target = f"{src}/{entry.name}", f"{dst}/{entry.name}"
        if entry.is_symlink():
            os.symlink(os.readlink(source), target)
        elif entry.is_dir():
            _copy_tree(source, target, uid)
        else:
            with open(source, "rb") as reader, open(target, "wb") as writer:
                writer.write(reader.read())
            os.chown(target, uid, uid)


def spawn(path: str, argv: list[str], env: dict[str, str], cwd: str | None, targets: list[int], limits: list,
          setup: dict, fds: list[int]) -> dict:
    # Move the received fds above every target (close-on-exec), so the dup2 calls cannot clobber them.
    floor = max([1000, *targets]) + 1
    moved = [fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, floor) for fd in fds]
    for fd in fds:
        os.close(fd)
    try:
        netns = _netns(setup["netns"]) if "netns" in setup else None
        # This server is single-threaded and small, so a plain fork is cheap and safe here.
        pid = os.fork()
        if pid == 0:
            _child(path, argv, env, cwd, targets, limits, setup, moved, netns)
        return {"pid": pid}
    except OSError as error:
        return {"error": str(error)}
    finally:
        for fd in moved:
            os.close(fd)


def _child(path: str, argv: list[str], env: dict[str, str], cwd: str | None, targets: list[int], limits: list,
           setup: dict, moved: list[int], netns: int | None) -> None:
    try:
        os.setsid()
        _prepare(setup, netns)
        for src, dst in zip(moved, targets, strict=True):
            os.dup2(src, dst)
        if cwd:
            os.chdir(cwd)
        for which, soft, hard in limits:
            resource.setrlimit(which, (soft, hard))
        os.execve(path, argv, env)
    except BaseException as error:  # noqa: BLE001 - the child must never return into the server loop
        os.write(2, f"csp.sandbox: could not start the program: {error}\n".encode())
    finally:
        os._exit(127)


_view_namespace = False  # whether this server has its own mount namespace for views yet


def build_view(at: str, entries: list) -> dict:
    """Assemble, once, the tree programs see under /opt and /etc: one bind for bubblewrap instead of dozens.

    Done in this server's own mount namespace (a slave of the host's: nothing propagates back), which
    every program's launcher inherits. `entries` are (kind, host, inner): bind, dir, symlink, file, hide."""
    global _view_namespace
    try:
        if not _view_namespace:
            _check(LIBC.unshare(CLONE_NEWNS), "unshare")
            _mount(None, "/", None, MS_REC | MS_SLAVE, None)
            _view_namespace = True
        _mount("tmpfs", at, "tmpfs", MS_NOSUID | MS_NODEV, "mode=0755,size=4m")
        for kind, host, inner in entries:
            target = at + inner
            os.makedirs(os.path.dirname(target), mode=0o755, exist_ok=True)
            if kind == "dir":
                os.makedirs(target, mode=0o755, exist_ok=True)
            elif kind == "symlink":
                os.symlink(host, target)
            elif kind == "file":
                with open(target, "w") as handle:
                    handle.write(host)
                os.chmod(target, 0o644)
            elif kind == "hide":
                _mount("tmpfs", target, "tmpfs", MS_NOSUID | MS_NODEV | MS_RDONLY, "mode=0755,size=4k")
            else:
                if os.path.isdir(host):
                    os.makedirs(target, mode=0o755, exist_ok=True)
                else:
                    open(target, "w").close()
                _mount(host, target, None, MS_BIND | MS_REC, None)
                _mount(None, target, None, MS_BIND | MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV, None)
        return {"ok": True}
    except OSError as error:
        return {"error": str(error)}


def reap(pid: int) -> dict:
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
    if "spawn" in request:
        path, argv, env, cwd, targets, limits, setup = request["spawn"]
        reply = spawn(path, argv, env, cwd, targets, limits, setup, fds)
    elif "view" in request:
        reply = build_view(*request["view"])
    else:
        reply = reap(request["reap"])
    SOCK.send(json.dumps(reply).encode())
