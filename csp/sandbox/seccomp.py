"""The seccomp filter every program runs under: kernel interfaces a planning program never needs.

Built once with libseccomp (PyPI `pyseccomp`, a ctypes binding of the system's libseccomp.so.2) and
exported as classic BPF, which bubblewrap loads with `--seccomp FD` (the fallbacks load it in the
supervisor). Every denied call fails with EPERM; the rest of the kernel is allowed.
"""

from __future__ import annotations

import errno
import functools
import logging
import os
import tempfile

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
    for name in DENIED_WITH_NEWUSER:
        filt.add_rule(sc.ERRNO(errno.EPERM), name, sc.Arg(0, sc.MASKED_EQ, CLONE_NEWUSER, CLONE_NEWUSER))
    for name in ENOSYS_CALLS:
        filt.add_rule(sc.ERRNO(errno.ENOSYS), name)
    with tempfile.TemporaryFile() as handle:
        filt.export_bpf(handle)
        handle.flush()
        handle.seek(0)
        return handle.read()


def bpf_fd() -> int | None:
    """A fresh inheritable memfd holding the filter (bubblewrap reads and closes it)."""
    program = bpf()
    if program is None:
        return None
    fd = os.memfd_create("csp-seccomp", 0)
    os.write(fd, program)
    os.lseek(fd, 0, os.SEEK_SET)
    return fd
