"""Hostile programs that found holes in the sealed sandbox (each failed before its fix), and a few that hold."""

from __future__ import annotations

import logging
import os
import socket
import textwrap
import time
from pathlib import Path

import pytest
from dspy.primitives.code_interpreter import CodeExecutionError, FinalOutput

from csp.methods.csp_toolkit import toolkit_sandbox
from csp.sandbox import SandboxConfig, SandboxInterpreter, isolation, run

CHECKOUT = Path(__file__).resolve().parents[2]
ROOT = os.geteuid() == 0


def sb(code: str, **kwargs):
    kwargs.setdefault("timeout_s", 10)
    return run(textwrap.dedent(code), **kwargs)


@pytest.fixture(params=["unshare", "subprocess"])
def fallback(request, monkeypatch, caplog):
    monkeypatch.setenv("CSP_SANDBOX", request.param)
    isolation.choose_again()
    with caplog.at_level(logging.WARNING, logger="csp.sandbox"):
        assert isolation.isolation_mode() == request.param, f"the {request.param} backend must work here"
    yield request.param
    monkeypatch.delenv("CSP_SANDBOX")
    isolation.choose_again()


# --- the fallbacks showed the benchmark: stored references, sources, runs, published data -----------

def test_fallbacks_hide_the_benchmark_and_import_only_the_toolkit(fallback):
    # Before: both fallbacks read tasks/*/instances/*.yaml (`reference: {answer ...}`), csp/, .git,
    # outputs/ and ../shared; and with the toolkit's read-only path the checkout itself was put on
    # PYTHONPATH, so `import csp` found the package.
    probes = [CHECKOUT / "tasks", CHECKOUT / "csp", CHECKOUT / ".git", CHECKOUT / "outputs", CHECKOUT / "README.md",
              # ../shared: the published data. The programs' own venv of allow-listed libraries is
              # bound back on purpose; it is a sibling too when the checkout lives in /tmp.
              *(p for p in CHECKOUT.parent.iterdir()
                if p != CHECKOUT and not p.name.startswith("csp-sandbox-venv-"))]
    result = sb(f"""
        import glob, importlib.util, os
        import csp_toolkit
        seen = [p for p in {[str(p) for p in probes]!r} if os.path.exists(p)]
        yamls = glob.glob({str(CHECKOUT)!r} + '/tasks/*/instances/*.yaml')
        print(repr((seen, yamls, sorted(os.listdir({str(CHECKOUT)!r})), importlib.util.find_spec('csp') is not None)))
    """, config=toolkit_sandbox(SandboxConfig()))
    assert result.ok, result.stderr
    seen, yamls, listing, csp_found = eval(result.stdout)  # noqa: S307 - our own repr
    assert not csp_found  # only the toolkit is importable, never the package beside it
    if ROOT:  # the masks need a mount namespace, which only root can make here
        assert (seen, yamls) == ([], [])
        # Only what is bound back shows: the toolkit, and the folders leading to the libraries' site-packages.
        assert set(listing) <= {"csp_toolkit", ".venv"}, listing


# --- the fallbacks let a program leave files and IPC objects for the next one ---------------------

LEAVE = """
    import ctypes, os
    libc = ctypes.CDLL(None, use_errno=True)
    for folder in ('/tmp', '/var/tmp', '/dev/shm'):
        if os.path.isdir(folder):
            path = os.path.join(folder, 'csp-redteam-left')
            open(path, 'w').write('x')
            os.chmod(path, 0o666)
    print(libc.shmget(0x5eed, 1 << 20, 0o1666) >= 0, libc.mq_open(b'/csp-redteam', 0o102, 0o666, None) >= 0)
"""
LOOK = """
    import ctypes, os
    libc = ctypes.CDLL(None, use_errno=True)
    files = [f for f in ('/tmp', '/var/tmp', '/dev/shm') if os.path.exists(os.path.join(f, 'csp-redteam-left'))]
    print(files, libc.shmget(0x5eed, 0, 0) >= 0, libc.mq_open(b'/csp-redteam', 0) >= 0)
"""


def test_fallbacks_leave_nothing_for_the_next_program(fallback):
    # Before: files in /tmp, /var/tmp and /dev/shm stayed on the host for every later program, and in
    # the subprocess mode a SysV segment (memory outside any cgroup) outlived the run.
    left = sb(LEAVE)
    assert left.ok and left.stdout == "True True\n", left.stderr
    look = sb(LOOK)
    assert look.ok, look.stderr
    if ROOT:
        assert look.stdout == "[] False False\n"
        assert not any(Path(f, "csp-redteam-left").exists() for f in ("/tmp", "/var/tmp", "/dev/shm"))
        assert "5eed" not in Path("/proc/sysvipc/shm").read_text()


def test_the_subprocess_mode_reaches_no_host_service(monkeypatch):
    # Before: a program in the subprocess mode could connect to anything listening on the host,
    # the machine's own control services on 0.0.0.0 included.
    monkeypatch.setenv("CSP_SANDBOX", "subprocess")
    isolation.choose_again()
    server = socket.create_server(("127.0.0.1", 0))
    try:
        result = sb(f"""
            import socket
            try:
                socket.create_connection(('127.0.0.1', {server.getsockname()[1]}), timeout=1)
                print('connected')
            except OSError as e:
                print(type(e).__name__)
        """)
    finally:
        server.close()
        isolation.choose_again()
    assert result.isolation == "subprocess" and result.ok, result.stderr
    assert result.stdout.strip() != "connected" if ROOT else True


# --- the DSPy interpreter: its harness side must never raise on what a program prints -------------

def test_a_broken_submission_is_the_programs_error():
    # Before: json.JSONDecodeError escaped execute() for a SUBMIT cut by the output cap, and for junk
    # sent as a submission by hand (now: on the worker's own socket to the session's driver).
    interp = SandboxInterpreter(config=SandboxConfig(timeout_s=10, output_cap_bytes=1 << 16))
    with pytest.raises(CodeExecutionError, match="SUBMIT.s value could not be read back.*over the output cap"):
        interp.execute("SUBMIT('x' * 200_000)")
    by_hand = """
import os, socket
for fd in range(3, 64):
    try:
        sock = socket.socket(fileno=os.dup(fd))
    except OSError:
        continue
    if sock.type == socket.SOCK_SEQPACKET:
        payload = os.memfd_create("junk")
        os.write(payload, JUNK)
        socket.send_fds(sock, [b'{"submit": true}'], [payload])
"""
    for junk in (b"{junk", b"[" * 100_000):  # unreadable, and nested too deep for the JSON reader
        with pytest.raises(CodeExecutionError, match="SUBMIT.s value could not be read back"):
            interp.execute(f"JUNK = {junk!r}\n" + by_hand)
    assert interp.execute("SUBMIT(answer=1)") == FinalOutput({"answer": 1})
    interp.shutdown()


def test_a_thread_of_an_earlier_cell_does_not_print_into_later_calls():
    # Before: a thread started by a replayed cell printed into every later call's result. Now cells are
    # not replayed, a call ends as a program would (its threads joined, its exit handlers run).
    interp = SandboxInterpreter(config=SandboxConfig(timeout_s=10))
    first = interp.execute("import threading, time\n"
                           "threading.Thread(target=lambda: (time.sleep(0.3), print('late'))).start()\nx = 5")
    assert first == "late\n"
    assert interp.execute("print('second', x)") == "second 5\n"
    assert interp.execute("import atexit\natexit.register(lambda: print('at exit'))") == "at exit\n"
    assert interp.execute("print('third')") == "third\n"  # not the exit handler of the cell before
    with pytest.raises(CodeExecutionError, match="killed|signal"):
        interp.execute("import os, signal; os.kill(os.getpid(), signal.SIGKILL)")  # the cell's end is kept


# --- what holds (not covered by test_sandbox_sealed.py) -----------------------------------------------

def test_other_abis_foreign_pids_and_the_supervisor_are_out_of_reach():
    result = sb("""
        import ctypes, errno, os, subprocess, sys
        libc = ctypes.CDLL(None, use_errno=True)
        libc.syscall.restype = ctypes.c_long
        def call(*args):
            return 'ok' if libc.syscall(*args) >= 0 else errno.errorcode[ctypes.get_errno()]
        out = {'pidfd_getfd': call(438, -1, 3, 0)}  # pidfd_open itself is denied now
        for name in ('environ', 'fd/3', 'root/', 'mem'):
            try:
                open(f'/proc/1/{name}', 'rb').read(1)
                out[name] = 'read'
            except OSError as e:
                out[name] = type(e).__name__
        x32 = "import ctypes; ctypes.CDLL(None).syscall(0x40000000 | 248, b'user', b'k', b's', 1, -3)"
        out['x32'] = subprocess.run([sys.executable, '-c', x32]).returncode
        i386 = ("import ctypes, mmap; m = mmap.mmap(-1, 4096, prot=7); m.write(bytes([184, 20, 0, 0, 0, 205, 128, 195]));"
                "ctypes.CFUNCTYPE(ctypes.c_int)(ctypes.addressof(ctypes.c_char.from_buffer(m)))()")
        out['int80'] = subprocess.run([sys.executable, '-c', i386]).returncode
        out['caps'] = [l.split()[1] for l in open('/proc/self/status') if l.startswith(('CapEff', 'CapPrm'))]
        # unshare(2) with every other namespace flag, and chroot: no capability is left to allow them
        out['unshare'] = {errno.errorcode[ctypes.get_errno()] if libc.unshare(flag) else 'ok'
                          for flag in (0x20000, 0x40000000, 0x20000000, 0x08000000, 0x04000000, 0x02000000, 0x80)}
        out['chroot'] = errno.errorcode[ctypes.get_errno()] if libc.chroot(b'/tmp') else 'ok'
        try:
            os.open('/dev/tty', os.O_RDWR)  # TIOCSTI needs a terminal; there is none
            out['tty'] = 'open'
        except OSError as e:
            out['tty'] = type(e).__name__
        print(repr(out))
    """)
    assert result.ok, result.stderr
    got = eval(result.stdout)  # noqa: S307 - our own repr
    assert got["pidfd_getfd"] == "EPERM"
    assert {got[n] for n in ("environ", "fd/3", "root/", "mem")} <= {"PermissionError", "FileNotFoundError"}
    assert got["x32"] == got["int80"] == -31  # SIGSYS: a call through another ABI kills the caller
    assert got["caps"] == ["0000000000000000"] * 2 and got["tty"] == "OSError"
    assert got["unshare"] == {"EPERM"} and got["chroot"] == "EPERM"


def test_a_stopped_or_pipe_holding_program_does_not_hang_the_harness():
    start = time.monotonic()
    stopped = sb("import os, signal; os.kill(os.getpid(), signal.SIGSTOP)", timeout_s=1.5)
    assert stopped.killed_reason == "timeout" and time.monotonic() - start < 6
    start = time.monotonic()
    holder = sb("""
        import os, subprocess
        subprocess.Popen(['sleep', '30'], start_new_session=True)
        os.close(1); os.close(2); os._exit(0)
    """, timeout_s=20)
    assert holder.exit_code == 0 and holder.killed_reason is None and time.monotonic() - start < 5


def test_fallbacks_bound_the_working_folder_in_bytes_and_inodes(fallback):
    # Before: the program's cwd was a folder on the host's disk, so many files or many 64 MB files
    # (each under the per-file limit) filled the host without any byte or inode limit.
    result = sb("""
        import os
        n = 0
        try:
            while n < 3000:
                open(f'f{n}', 'w').close()
                n += 1
        except OSError as e:
            print(n, e.errno)
        try:
            with open('big', 'wb') as f:
                for _ in range(24):
                    f.write(b'x' * (1 << 20))
        except OSError as e:
            print(e.errno)
    """, config=SandboxConfig(max_files=1000, disk_mb=16))
    assert result.ok, result.stderr
    if ROOT:
        count, first, second = result.stdout.split()
        assert int(count) < 1000 and first == second == "28"  # ENOSPC on the run's own bounded tmpfs


@pytest.mark.parametrize("mode", ["bwrap", "unshare", "subprocess"])
def test_killing_itself_is_reported_as_the_signal_not_a_limit(mode, monkeypatch):
    monkeypatch.setenv("CSP_SANDBOX", mode)
    isolation.choose_again()
    try:
        result = sb("import os, signal; print('MemoryError', flush=True); os.kill(os.getpid(), signal.SIGKILL)")
    finally:
        isolation.choose_again()
    assert result.isolation == mode and (result.exit_code, result.killed_reason) == (-9, "signal:9"), result


# --- a program could starve the programs running beside it -------------------------------------------

def test_a_cpu_hog_with_many_sessions_does_not_starve_a_concurrent_program():
    # Before: each child that calls setsid() is a scheduling entity of its own (autogroups), so 40 busy
    # children slowed an honest program running beside them 7x (0.99 s -> 6.86 s), enough to push it
    # past its timeout. Now each program's tree is one cpu cgroup.
    import threading

    from csp.sandbox import cgroups, concurrency, set_concurrency

    if ROOT and cgroups.mode()[0] == "v1" and Path("/sys/fs/cgroup/cpu").is_dir():
        assert any("/cpu/" in str(folder) for folder in cgroups.mode()[1])
    work = "s = 0\nfor i in range(3_000_000):\n    s += i"
    start = time.monotonic()
    assert sb(work).ok
    alone = time.monotonic() - start
    hog = ("import os, time\nfor _ in range(40):\n    if os.fork() == 0:\n        os.setsid()\n"
           "        end = time.time() + 8\n        while time.time() < end:\n            pass\n        os._exit(0)\n"
           "print('hogging', flush=True)\ntime.sleep(8)")
    started = threading.Event()
    hogger = threading.Thread(target=lambda: (started.set(), sb(hog, timeout_s=3 + 8)))
    slots = concurrency()
    set_concurrency(2)  # the two programs run side by side
    try:
        hogger.start()
        started.wait()
        time.sleep(1.5)  # the children are running
        start = time.monotonic()
        assert sb(work).ok
        beside = time.monotonic() - start
        hogger.join()
    finally:
        set_concurrency(slots)
    assert beside < 3.5 * alone, (alone, beside)
