"""The seccomp filter every program runs under: kernel interfaces a planning program never needs.

Built once with libseccomp (PyPI `pyseccomp`, a ctypes binding of the system's libseccomp.so.2) and
exported as classic BPF, which bubblewrap loads with `--seccomp FD` (the fallbacks load it in the
supervisor). Four kinds of rule, the rest of the kernel allowed:

* `DENIED` calls fail with EPERM;
* sockets: only the families of `SOCKET_FAMILIES` can be made; every other one (AF_VSOCK, whose port
  space is the host's, AF_PACKET, AF_ALG, AF_KEY, AF_BLUETOOTH, ...) fails with EAFNOSUPPORT, as on a
  kernel without it;
* `NO_OPS`: calls that would let a program evict or flush what its neighbours read (the page cache,
  the host's disks) return success and do nothing;
* clone/unshare with CLONE_NEWUSER fail with EPERM, clone3 with ENOSYS.
"""

from __future__ import annotations

import errno
import functools
import logging
import os
import tempfile
from typing import Any

log = logging.getLogger("csp.sandbox")

CLONE_NEWUSER = 0x10000000

# name -> why it is denied (the README's table is this list).
DENIED: dict[str, str] = {
    "setns": "joining another namespace",
    "mount": "mounting (a private tmpfs of half the host's memory in an own user namespace)",
    "umount2": "unmounting what hides the host",
    "pivot_root": "changing the root of a mount namespace",
    "fsopen": "the new mount API", "fsconfig": "the new mount API", "fsmount": "the new mount API",
    "fspick": "the new mount API", "move_mount": "the new mount API", "open_tree": "the new mount API",
    "mount_setattr": "the new mount API",
    "keyctl": "the kernel keyring outlives the program and is shared by uid",
    "add_key": "the kernel keyring", "request_key": "the kernel keyring",
    "io_uring_setup": "io_uring: a large, often-exploited kernel surface",
    "io_uring_enter": "io_uring", "io_uring_register": "io_uring",
    "userfaultfd": "a classic exploitation aid",
    "bpf": "loading programs into the kernel",
    "perf_event_open": "kernel profiling interface, frequent exploit target",
    "ptrace": "inspecting or steering other processes",
    "process_vm_readv": "reading another process's memory",
    "process_vm_writev": "writing another process's memory",
    "process_madvise": "advising (paging out) another process's memory",
    "kcmp": "comparing another process's file descriptors",
    "pidfd_open": "a handle on another process (the harness, in the weaker modes)",
    "pidfd_getfd": "taking another process's file descriptors",
    "pidfd_send_signal": "signalling through a process handle",
    "name_to_handle_at": "file handles, which open_by_handle_at turns into files outside every mount",
    "open_by_handle_at": "opening files outside every mount",
}

# Socket families a program may create, and why it needs them. Both INET families only ever reach
# the program's own network namespace (loopback, nothing else).
SOCKET_FAMILIES: dict[int, str] = {
    1: "AF_UNIX: socketpair for multiprocessing pipes and asyncio's self-pipe",
    2: "AF_INET: loopback servers a program starts for itself (multiprocessing managers, asyncio)",
    10: "AF_INET6: the same on ::1",
    16: "AF_NETLINK, NETLINK_ROUTE only: glibc's getaddrinfo(AI_ADDRCONFIG) and if_nameindex read the "
        "namespace's own interfaces",
}
NETLINK, NETLINK_ROUTE = 16, 0
# Above every family a kernel knows (AF_MAX is 46 in Linux 6.x): one range rule covers the rest, and any
# value with high bits set (the kernel reads only the low 32 bits of an int argument).
_FAMILY_CEILING = 64
SOCKET_CALLS = ("socket", "socketpair")

# name -> (argument, value) or None: calls turned into successful no-ops (with that argument only, when given).
MADV_COLD, MADV_PAGEOUT = 20, 21
NO_OPS: dict[str, tuple[tuple[int, int], ...]] = {
    "fadvise64": (),  # POSIX_FADV_DONTNEED drops shared libraries from the page cache for everyone
    "readahead": (),
    "madvise": ((2, MADV_COLD), (2, MADV_PAGEOUT)),  # reclaim a file's pages, even ones others use
    "sync": (),  # writes back every filesystem of the host
    "syncfs": (),
}
# Denied only when asked to make a user namespace (threads and fork use clone without the flag).
DENIED_WITH_NEWUSER = ("clone", "unshare")
# clone3 passes its flags in memory a filter cannot read: it answers ENOSYS, so the C library falls
# back to clone, where CLONE_NEWUSER is visible and denied.
ENOSYS_CALLS = ("clone3",)


@functools.cache
def bpf() -> bytes | None:
    """The filter as classic BPF for this machine's architecture, or None without libseccomp."""
    try:
        import pyseccomp as sc
    except (ImportError, OSError) as error:
        log.warning("csp.sandbox: no seccomp filter (pyseccomp/libseccomp unavailable: %s)", error)
        return None
    filt = sc.SyscallFilter(sc.ALLOW)
    for name in DENIED:
        try:
            filt.add_rule(sc.ERRNO(errno.EPERM), name)
        except (RuntimeError, ValueError, OSError):  # a call this kernel/architecture does not have
            log.debug("csp.sandbox: seccomp: no syscall %s here", name)
    for name in SOCKET_CALLS:
        _family_rules(sc, filt, name)
    for name, only in NO_OPS.items():
        try:
            if not only:
                filt.add_rule(sc.ERRNO(0), name)
            for arg, value in only:
                filt.add_rule(sc.ERRNO(0), name, sc.Arg(arg, sc.EQ, value))
        except (RuntimeError, ValueError, OSError):
            log.debug("csp.sandbox: seccomp: no syscall %s here", name)
    for name in DENIED_WITH_NEWUSER:
        filt.add_rule(sc.ERRNO(errno.EPERM), name, sc.Arg(0, sc.MASKED_EQ, CLONE_NEWUSER, CLONE_NEWUSER))
    for name in ENOSYS_CALLS:
        filt.add_rule(sc.ERRNO(errno.ENOSYS), name)
    with tempfile.TemporaryFile() as handle:
        filt.export_bpf(handle)
        handle.flush()
        handle.seek(0)
        return handle.read()


def _family_rules(sc: Any, filt: Any, call: str) -> None:
    """EAFNOSUPPORT for every family outside SOCKET_FAMILIES (and for netlink beyond NETLINK_ROUTE)."""
    refused = sc.ERRNO(errno.EAFNOSUPPORT)
    for family in range(_FAMILY_CEILING):
        if family not in SOCKET_FAMILIES:
            filt.add_rule(refused, call, sc.Arg(0, sc.EQ, family))
    filt.add_rule(refused, call, sc.Arg(0, sc.GE, _FAMILY_CEILING))
    filt.add_rule(refused, call, sc.Arg(0, sc.EQ, NETLINK), sc.Arg(2, sc.NE, NETLINK_ROUTE))


def bpf_fd() -> int | None:
    """A fresh inheritable memfd holding the filter (bubblewrap reads and closes it)."""
    program = bpf()
    if program is None:
        return None
    fd = os.memfd_create("csp-seccomp", 0)
    os.write(fd, program)
    os.lseek(fd, 0, os.SEEK_SET)
    return fd
