"""The first process of every sandboxed program: drops privileges, runs main.py, reports how it ended.

Run as `python -s -B -c <this source> STATUS_FD UID BPF_FD REAPER CPU_S`. It forks once: the child
becomes the program (uid UID when >= 0, the seccomp filter from BPF_FD when >= 0, then main.py run as
`__main__` in the same, already started interpreter, so no second start-up is paid, and ended without
the interpreter's teardown, see _finish); the parent
waits, and writes the child's own wait status, rusage and its waited-for children's CPU time (apart
from its own) as a Python literal to STATUS_FD, a pipe the
program cannot reach (it is closed in the child, and the parent is another uid or not dumpable).
Under bubblewrap the parent is pid 1, so everything the program started dies when it returns;
elsewhere (REAPER=1) it is a child subreaper and kills every descendant left before it reports.
"""

# The C module: signal.py would import enum, milliseconds per program.
import _signal as signal  # type: ignore[import-not-found]  # the C module under signal.py has no stubs
import os
import sys
import time


def _libc():
    import ctypes  # imported here: only the programs that need libc pay for loading ctypes

    return ctypes.CDLL(None, use_errno=True)


def _load_filter(fd: int) -> None:
    import ctypes

    libc = _libc()
    program = b""
    while chunk := os.read(fd, 65536):
        program += chunk
    os.close(fd)

    class Prog(ctypes.Structure):
        _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_char_p)]

    prog = Prog(len(program) // 8, program)
    if libc.prctl(38, 1, 0, 0, 0) or libc.prctl(22, 2, ctypes.byref(prog), 0, 0):  # NO_NEW_PRIVS, SECCOMP
        raise OSError(ctypes.get_errno(), "could not load the seccomp filter")


def _run_main() -> None:
    path = os.path.join(os.getcwd(), "main.py")
    sys.argv = [path]
    sys.path[0] = os.getcwd()
    module = type(sys)("__main__")
    module.__file__ = path
    module.__dict__["__builtins__"] = __builtins__
    sys.modules["__main__"] = module
    try:
        with open(path, "rb") as handle:
            exec(compile(handle.read(), path, "exec"), module.__dict__)
    except SystemExit:
        raise
    except BaseException as error:
        # The program's frames only (the default hook prints error.__traceback__, so trim it there too).
        program_frames = error.__traceback__.tb_next if error.__traceback__ is not None else None
        sys.excepthook(type(error), error.with_traceback(program_frames), program_frames)
        sys.exit(1)


def _exit_status(error: SystemExit) -> int:
    """The status the interpreter exits with for a SystemExit (a code that is no number printed, status 1)."""
    if error.code is None:
        return 0
    if isinstance(error.code, int):
        return error.code & 0xFF  # as the kernel keeps it
    print(error.code, file=sys.stderr)
    return 1


def _release_main_globals() -> None:
    """Drop the program's globals as the interpreter's shutdown does (underscored names first, then the
    rest but `__builtins__`), so finalisers of objects only they hold run, and print, as they would."""
    main = sys.modules.get("__main__")
    namespace = getattr(main, "__dict__", {})
    for first in (True, False):
        for name in [n for n in namespace if n != "__builtins__" and n.startswith("_") == first]:
            namespace[name] = None


def _flush_open_files() -> None:
    """Flush every open file object, text layers before the buffers under them, as their finalisers would."""
    import _io
    import gc

    files = [o for o in gc.get_objects() if isinstance(o, _io._IOBase)]
    text, binary = [f for f in files if isinstance(f, _io._TextIOBase)], [f for f in files if not isinstance(f, _io._TextIOBase)]
    for handle in (sys.stdout, sys.stderr, *text, *binary):  # sys.stdout may be any object with a flush
        try:
            handle.flush()
        except Exception:  # closed, detached, or a broken pipe: what its finaliser would ignore too
            pass


def _finish(status: int) -> None:
    """End the program as the interpreter's shutdown would for what it can observe (non-daemon threads
    joined, atexit handlers run, the program's globals released, open files flushed), then exit without
    tearing the interpreter down: freeing every object one by one cost a trivial program more than its start."""
    threading = sys.modules.get("threading")
    try:
        if threading is not None:
            threading._shutdown()
        import atexit

        atexit._run_exitfuncs()
    except SystemExit as error:
        status = _exit_status(error)
    _release_main_globals()
    _flush_open_files()
    os._exit(status)


def _kill_descendants() -> None:
    while True:
        children: set[int] = set()
        for tid in os.listdir("/proc/self/task"):
            try:
                with open(f"/proc/self/task/{tid}/children") as handle:
                    children.update(int(p) for p in handle.read().split())
            except OSError:
                pass
        for pid in children:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        try:
            os.wait4(-1, 0)
        except ChildProcessError:
            if not children:
                return


def _cpu_clock(pid: int) -> int:
    """The clock id of process `pid`'s CPU time (MAKE_PROCESS_CPUCLOCK(pid, CPUCLOCK_SCHED) of the kernel)."""
    return ((~pid) << 3) | 2


def _children_cpu(pid: int) -> float:
    """CPU seconds of the children the exited, unreaped program waited for (cutime + cstime, proc(5) 16-17)."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as handle:
            fields = handle.read().rpartition(b")")[2].split()
    except OSError:
        return 0.0
    return (int(fields[13]) + int(fields[14])) / os.sysconf("SC_CLK_TCK")


def _wait(pid: int, cpu_limit: float) -> dict:
    """Reap until the program is gone, killing it once its own CPU time (children's apart) reaches `cpu_limit`.

    The scheduler's exact runtime of the program's threads is read from its CPU clock; RLIMIT_CPU, a
    second higher, only backs this up (the kernel checks it against tick samples, which ran 10% ahead
    of the exact figure with three busy threads)."""
    clock, cpus = _cpu_clock(pid), max(1, len(os.sched_getaffinity(0)))
    status, usage, own, children, cpu_killed = None, None, 0.0, 0.0, False
    while status is None:
        try:
            # WNOWAIT: an exited program stays a zombie a moment, so its CPU figures can still be read.
            got = os.waitid(os.P_ALL, 0, os.WEXITED | os.WNOWAIT | os.WNOHANG)
        except ChildProcessError:
            break
        if got is None:
            used = time.clock_gettime(clock)
            if used >= cpu_limit and not cpu_killed:
                os.kill(pid, signal.SIGKILL)
                cpu_killed = True
            # Its threads cannot burn the rest in less wall time than this; SIGCHLD (blocked) wakes us sooner.
            signal.sigtimedwait([signal.SIGCHLD], max(0.01, (cpu_limit - used) / cpus))
            continue
        if got.si_pid == pid:
            own, children = time.clock_gettime(clock), _children_cpu(pid)
        _, code, rusage = os.wait4(got.si_pid, 0)
        if got.si_pid == pid:
            status, usage = code, rusage
    return {"status": status, "cpu": own, "children_cpu": children, "cpu_killed": cpu_killed,
            "maxrss": usage.ru_maxrss if usage else 0}


def _supervise() -> None:
    status_fd, uid, bpf_fd, reaper = (int(a) for a in sys.argv[1:5])
    cpu_limit = float(sys.argv[5])
    if reaper:
        _libc().prctl(36, 1, 0, 0, 0)  # PR_SET_CHILD_SUBREAPER: orphans (setsid daemons) come to us
    if uid < 0:
        _libc().prctl(4, 0, 0, 0, 0)  # PR_SET_DUMPABLE 0: same uid, so keep /proc/<us>/fd closed to it
    sys.stdout.flush()
    signal.pthread_sigmask(signal.SIG_BLOCK, [signal.SIGCHLD])  # for sigtimedwait in _wait
    pid = os.fork()
    if pid == 0:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, [signal.SIGCHLD])
        os.close(status_fd)
        if uid >= 0:
            os.setgroups([])
            os.setresgid(uid, uid, uid)
            os.setresuid(uid, uid, uid)
        if bpf_fd >= 0:
            _load_filter(bpf_fd)
        try:
            _run_main()
            status = 0
        except SystemExit as error:
            status = _exit_status(error)
        _finish(status)
    if bpf_fd >= 0:
        os.close(bpf_fd)
    for fd in (0, 1, 2):
        os.close(fd)  # the program's pipes close when the program (not we) is done with them
    report = _wait(pid, cpu_limit)
    if reaper:
        _kill_descendants()
    os.write(status_fd, repr(report).encode())
    status = report["status"]
    code = os.waitstatus_to_exitcode(status) if status is not None else 125
    os._exit(code if code >= 0 else 128 - code)


_supervise()
