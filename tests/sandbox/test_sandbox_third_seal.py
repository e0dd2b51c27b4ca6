"""Hostile programs against the third seal, in every mode: socket families, the harness's own process,
host services, the bounded work dir, honest kill reasons and the neighbours' page cache."""

from __future__ import annotations

import json
import logging
import os
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import textwrap
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest

from csp import sandbox
from csp.run.settings import RunSettings
from csp.sandbox import isolation, run, seccomp

ROOT = os.geteuid() == 0
MODES = ["bwrap", "unshare", "subprocess"]


def sb(code: str, **kwargs) -> sandbox.Execution:
    kwargs.setdefault("timeout_s", 20)
    return run(textwrap.dedent(code), **kwargs)


@pytest.fixture(scope="module", params=MODES)
def mode(request) -> Iterator[str]:
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("CSP_SANDBOX", request.param)
        isolation.choose_again()
        logging.getLogger("csp.sandbox").disabled = True  # the fallbacks' loud warnings: tested elsewhere
        try:
            assert isolation.isolation_mode() == request.param, f"the {request.param} backend must work here"
            yield request.param
        finally:
            logging.getLogger("csp.sandbox").disabled = False
            patch.delenv("CSP_SANDBOX")
            isolation.choose_again()


@pytest.fixture(scope="module")
def host_dir() -> Iterator[Path]:
    """A folder outside /tmp, /var/tmp and /dev/shm that the program's uid could otherwise enter."""
    if not os.access("/var/lib", os.W_OK):
        pytest.skip("/var/lib is not writable here: no host folder outside the scratch folders to test with")
    folder = Path(tempfile.mkdtemp(prefix="csp-test-host-", dir="/var/lib"))
    folder.chmod(0o755)
    yield folder
    shutil.rmtree(folder, ignore_errors=True)


# --- 1. socket families: an allow-list, EAFNOSUPPORT for the rest ------------------------------------

# (name, family, type, protocol) -> expected: "ok" or the errno's name
FAMILIES = [
    ("AF_UNIX", 1, socket.SOCK_STREAM, 0, "ok"),
    ("AF_INET", 2, socket.SOCK_STREAM, 0, "ok"),
    ("AF_INET6", 10, socket.SOCK_STREAM, 0, "ok"),
    ("AF_NETLINK/ROUTE", 16, socket.SOCK_RAW, 0, "ok"),
    ("AF_NETLINK/KOBJECT_UEVENT", 16, socket.SOCK_RAW, 15, "EAFNOSUPPORT"),
    ("AF_NETLINK/SOCK_DIAG", 16, socket.SOCK_RAW, 4, "EAFNOSUPPORT"),
    ("AF_NETLINK/AUDIT", 16, socket.SOCK_RAW, 9, "EAFNOSUPPORT"),
    ("AF_VSOCK", 40, socket.SOCK_STREAM, 0, "EAFNOSUPPORT"),
    ("AF_PACKET", 17, socket.SOCK_RAW, 0, "EAFNOSUPPORT"),
    ("AF_ALG", 38, socket.SOCK_SEQPACKET, 0, "EAFNOSUPPORT"),
    ("AF_KEY", 15, socket.SOCK_RAW, 2, "EAFNOSUPPORT"),
    ("AF_BLUETOOTH", 31, socket.SOCK_STREAM, 0, "EAFNOSUPPORT"),
    ("AF_CAN", 29, socket.SOCK_RAW, 1, "EAFNOSUPPORT"),
    ("AF_TIPC", 30, socket.SOCK_STREAM, 0, "EAFNOSUPPORT"),
    ("AF_RDS", 21, socket.SOCK_SEQPACKET, 0, "EAFNOSUPPORT"),
    ("AF_XDP", 44, socket.SOCK_RAW, 0, "EAFNOSUPPORT"),
    ("AF_QIPCRTR", 42, socket.SOCK_DGRAM, 0, "EAFNOSUPPORT"),
    ("AF_MCTP", 45, socket.SOCK_DGRAM, 0, "EAFNOSUPPORT"),
    ("family 63", 63, socket.SOCK_STREAM, 0, "EAFNOSUPPORT"),
    # The kernel reads only the low 32 bits of the family: 2^32 + AF_VSOCK is AF_VSOCK to it.
    ("AF_VSOCK with high bits", (1 << 32) | 40, socket.SOCK_STREAM, 0, "EAFNOSUPPORT"),
]

SOCKETS = """
import ctypes, errno, json, socket
libc = ctypes.CDLL(None, use_errno=True)
libc.syscall.restype = ctypes.c_long
out = {}
for name, family, kind, proto in FAMILIES:
    # The raw system call: Python's socket() would refuse a family above 2^31 before the kernel sees it.
    fd = libc.syscall(41, ctypes.c_long(family), ctypes.c_long(kind), ctypes.c_long(proto))  # socket(2)
    out[name] = "ok" if fd >= 0 else errno.errorcode[ctypes.get_errno()]
    if fd >= 0:
        libc.close(fd)
pair = (ctypes.c_int * 2)()
for name, family in (("socketpair AF_UNIX", 1), ("socketpair AF_VSOCK", 40), ("socketpair AF_TIPC", 30)):
    rc = libc.syscall(53, ctypes.c_long(family), ctypes.c_long(1), ctypes.c_long(0), pair)  # socketpair(2)
    out[name] = "ok" if rc == 0 else errno.errorcode[ctypes.get_errno()]
print(json.dumps(out))
"""


@pytest.fixture(scope="module")
def families(mode) -> dict[str, str]:
    table = [(name, family, int(kind), proto) for name, family, kind, proto, _ in FAMILIES]
    result = sb(f"FAMILIES = {table!r}\n" + SOCKETS)
    assert result.ok, result.stderr
    return json.loads(result.stdout)


@pytest.mark.parametrize(("name", "expected"), [(f[0], f[4]) for f in FAMILIES])
def test_only_the_allowed_socket_families_can_be_made(families, name, expected):
    # Before: AF_VSOCK worked inside bubblewrap and shared the host's port space.
    assert families[name] == expected


@pytest.mark.parametrize(("name", "expected"), [("socketpair AF_UNIX", "ok"), ("socketpair AF_VSOCK", "EAFNOSUPPORT"),
                                                ("socketpair AF_TIPC", "EAFNOSUPPORT")])
def test_socketpair_takes_the_same_allow_list(families, name, expected):
    assert families[name] == expected


def test_the_allow_list_names_why_each_family_is_needed():
    assert set(seccomp.SOCKET_FAMILIES) == {socket.AF_UNIX, socket.AF_INET, socket.AF_INET6, socket.AF_NETLINK}
    assert all(len(reason) > 20 for reason in seccomp.SOCKET_FAMILIES.values())


# --- 2. no window into the harness -------------------------------------------------------------------

HARNESS = """
import ctypes, errno, json, os, signal
libc = ctypes.CDLL(None, use_errno=True)
libc.syscall.restype = ctypes.c_long
out = {}
def attempt(name, action):
    try:
        action()
        out[name] = "ok"
    except OSError as error:
        out[name] = errno.errorcode.get(error.errno, str(error.errno))
attempt("environ", lambda: open(f"/proc/{HARNESS}/environ", "rb").read())
attempt("mem", lambda: open(f"/proc/{HARNESS}/mem", "rb").close())
attempt("fd", lambda: os.listdir(f"/proc/{HARNESS}/fd"))
attempt("kill", lambda: os.kill(HARNESS, 0))
attempt("pidfd_open", lambda: os.close(os.pidfd_open(HARNESS)))
def getfd():
    if libc.syscall(438, ctypes.c_long(-1), ctypes.c_long(0), ctypes.c_long(0)) < 0:  # pidfd_getfd(2)
        raise OSError(ctypes.get_errno(), "pidfd_getfd")
attempt("pidfd_getfd", getfd)
print(json.dumps(out))
"""


@pytest.fixture(scope="module")
def harness_window(mode) -> dict[str, str]:
    result = sb(f"HARNESS = {os.getpid()}\n" + HARNESS)
    assert result.ok, result.stderr
    return json.loads(result.stdout)


@pytest.mark.parametrize("probe", ["environ", "mem", "fd", "kill", "pidfd_open", "pidfd_getfd"])
def test_a_program_has_no_window_into_the_harness(harness_window, probe):
    # Before (subprocess mode, not root): the API key from /proc/<harness>/environ, a plan from its
    # memory, kill(harness, 0) and the harness's fd 0 through pidfd_getfd.
    assert harness_window[probe] != "ok"
    if probe.startswith("pidfd"):
        assert harness_window[probe] == "EPERM"  # seccomp's, whatever the pid


@pytest.fixture
def as_user(monkeypatch) -> Iterator[None]:
    """The rules as they apply to a harness that is not root (the run itself stays as it is)."""
    monkeypatch.setattr(isolation.os, "geteuid", lambda: 1000)
    isolation.allow_unsafe_mode(None)
    yield
    isolation.allow_unsafe_mode(None)
    isolation.choose_again()


@pytest.mark.parametrize("weak", ["unshare", "subprocess"])
def test_a_weak_mode_without_root_is_refused_in_one_line(as_user, monkeypatch, weak):
    monkeypatch.setattr(isolation, "isolation_mode", lambda: weak)
    with pytest.raises(sandbox.UnsafeSandbox) as refused:
        run("print('ran')")
    message = str(refused.value)
    assert "\n" not in message and f"sandbox.allow_unsafe_mode={weak}" in message


def test_the_interpreter_is_refused_at_once_in_a_weak_mode(as_user, monkeypatch):
    monkeypatch.setattr(isolation, "isolation_mode", lambda: "subprocess")
    with pytest.raises(sandbox.UnsafeSandbox):
        sandbox.SandboxInterpreter().execute("print('ran')")  # in the caller, not after a call's deadline


def test_consent_to_one_unsafe_mode_does_not_cover_another(as_user, monkeypatch):
    monkeypatch.setattr(isolation, "isolation_mode", lambda: "subprocess")
    sandbox.allow_unsafe_mode("unshare")
    with pytest.raises(sandbox.UnsafeSandbox):
        sandbox.checked_mode()


def test_an_accepted_unsafe_mode_warns_once_and_labels_every_result(as_user, monkeypatch, capsys):
    monkeypatch.setattr(isolation, "isolation_mode", lambda: "subprocess")
    monkeypatch.setattr(isolation, "_warned", set())
    sandbox.allow_unsafe_mode("subprocess")
    assert sandbox.checked_mode() == "subprocess"
    assert sandbox.checked_mode() == "subprocess"
    warnings = [line for line in capsys.readouterr().err.splitlines() if "UNSAFE MODE" in line]
    assert len(warnings) == 1
    assert sandbox.isolation_label().startswith("subprocess+unsafe+")


def test_bubblewrap_and_root_fallbacks_are_never_unsafe():
    assert sandbox.unsafe_reason("bwrap", 1000) is None
    assert all(sandbox.unsafe_reason(mode, 0) is None for mode in MODES)
    assert "unsafe" not in sandbox.isolation_label() or not ROOT


def test_the_run_config_names_the_consent_and_takes_only_a_weak_mode():
    base = {"task": {"name": "t"}, "model": {"id": "oracle", "name": "oracle", "provider": "oracle"}, "method": {"name": "csp"}}
    assert RunSettings.model_validate({**base, "sandbox": {"allow_unsafe_mode": "subprocess"}}).sandbox \
        .allow_unsafe_mode == "subprocess"
    with pytest.raises(ValueError):
        RunSettings.model_validate({**base, "sandbox": {"allow_unsafe_mode": "bwrap"}})
    with pytest.raises(sandbox.UnsafeSandbox):
        sandbox.allow_unsafe_mode("none")  # type: ignore[arg-type]  # a mode the type does not name, on purpose


def test_a_non_root_harness_is_refused_for_real():
    """The same rule from a real unprivileged uid, where this machine lets one start this interpreter."""
    if not ROOT or not shutil.which("setpriv"):
        pytest.skip("needs root and setpriv to drop to another uid")
    drop = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups", "--inh-caps=-all", "--bounding-set=-all", "--"]
    probe = subprocess.run([*drop, sys.executable, "-c", "import csp.sandbox"], capture_output=True,
                           cwd=Path(__file__).parents[2])
    if probe.returncode != 0:
        pytest.skip(f"uid 65534 cannot start {sys.executable} here (its prefix is private to root)")
    done = subprocess.run([*drop, sys.executable, "-c", "from csp.sandbox import run; run('print(1)')"],
                          capture_output=True, text=True, env={**os.environ, "CSP_SANDBOX": "subprocess"},
                          cwd=Path(__file__).parents[2])
    assert done.returncode != 0 and "sandbox.allow_unsafe_mode=subprocess" in done.stderr


# --- 3. no host service, pathname unix sockets included ---------------------------------------------

@pytest.fixture(scope="module")
def services(host_dir) -> Iterator[tuple[list[str], list[str]]]:
    """Listening pathname sockets (mode 0777) in a host folder and in the harness's temp dir."""
    places = [host_dir, Path(tempfile.mkdtemp(prefix="csp-test-svc-"))]
    accepted: list[str] = []
    servers = []
    for place in places:
        place.chmod(0o755)
        path = str(place / "service.sock")
        server = socket.socket(socket.AF_UNIX)
        server.bind(path)
        os.chmod(path, 0o777)
        server.listen()
        servers.append(server)

        def serve(server=server, path=path):
            try:
                while True:
                    server.accept()[0].close()
                    accepted.append(path)
            except OSError:
                pass

        threading.Thread(target=serve, daemon=True).start()
    yield [str(p / "service.sock") for p in places], accepted
    for server in servers:
        server.close()
    shutil.rmtree(places[1], ignore_errors=True)


def test_no_host_unix_socket_answers(mode, services):
    # Before: a 0777 socket under /var/lib answered programs under unshare and subprocess.
    paths, accepted = services
    result = sb(f"""
        import socket
        for path in {paths!r}:
            try:
                socket.socket(socket.AF_UNIX).connect(path)
                print("connected", path)
            except OSError as error:
                print(type(error).__name__)
    """)
    assert result.ok, result.stderr
    assert "connected" not in result.stdout and accepted == []


# --- 4. the work dir on a bounded tmpfs wherever the harness's temp dir is ---------------------------

@pytest.fixture
def temp_dir_on_host_disk(host_dir, monkeypatch) -> Path:
    folder = host_dir / f"tmp-{secrets.token_hex(4)}"
    folder.mkdir(mode=0o755)
    monkeypatch.setattr(tempfile, "tempdir", str(folder))
    return folder


def test_the_work_dir_is_bounded_in_bytes_wherever_the_temp_dir_is(mode, temp_dir_on_host_disk):
    # Before: with the harness's temp dir off /tmp, a program wrote 40 MB past disk_mb=16.
    result = sb("""
        import errno
        try:
            with open("big", "wb") as out:
                for _ in range(40):
                    out.write(b"x" * (1 << 20))
                    out.flush()
            print("wrote 40 MB")
        except OSError as error:
            print(errno.errorcode[error.errno])
    """, config=sandbox.SandboxConfig(timeout_s=20, disk_mb=16, max_files=500))
    assert result.ok, result.stderr
    assert result.stdout.strip() in {"ENOSPC", "EFBIG"}
    assert not any(temp_dir_on_host_disk.rglob("big"))


def test_the_work_dir_is_bounded_in_inodes_and_shares_one_bound(mode, temp_dir_on_host_disk):
    # Before: 1,500 files past max_files=500 on the host's disk.
    result = sb("""
        import errno, os
        made = 0
        try:
            for i in range(1500):
                open(f"f{i}", "w").close()
                made += 1
        except OSError as error:
            print(made, errno.errorcode[error.errno])
        written = []
        for folder in ("/tmp", "/var/tmp", "/dev/shm"):
            if os.path.isdir(folder):
                try:
                    with open(f"{folder}/blob", "wb") as out:
                        out.write(b"y" * (7 << 20))
                    written.append(folder)
                except OSError:
                    pass
        print(len(written))
    """, config=sandbox.SandboxConfig(timeout_s=20, disk_mb=16, max_files=500))
    assert result.ok, result.stderr
    files, scratch = result.stdout.split("\n")[:2]
    made, error = files.split()
    if ROOT or mode != "bwrap":  # bubblewrap without root has no inode option
        assert int(made) < 500 and error == "ENOSPC"
    assert int(scratch) <= 2  # /tmp, /var/tmp and /dev/shm take from the same 16 MB


# --- 5. killed_reason from the sandbox's own enforcement only ----------------------------------------

BURN = "import time\nt = time.process_time()\nwhile time.process_time() - t < {s}: pass"


def test_children_that_burn_the_cpu_limit_do_not_make_a_cpu_kill():
    # Before: two waited-for children burnt 1.3 s each under cpu_s=2, the program SIGKILLed itself,
    # and the supervisor's rusage (children included) made it killed_reason=cpu.
    result = sb(f"""
        import os, signal, subprocess, sys
        children = [subprocess.Popen([sys.executable, "-c", {BURN.format(s=0.4)!r}]) for _ in range(2)]
        for child in children:
            child.wait()
        os.kill(os.getpid(), signal.SIGKILL)
    """, cpu_s=0.5)
    assert result.killed_reason == "signal:9"
    assert result.cpu_s < 0.3 and result.children_cpu_s >= 0.75


def test_a_program_that_burns_its_own_limit_is_killed_for_cpu():
    result = sb("while True: pass", cpu_s=0.5)
    assert result.killed_reason == "cpu" and 0.5 <= result.cpu_s < 0.8
    assert result.children_cpu_s == 0.0


def test_threads_count_as_the_programs_own_cpu():
    result = sb("""
        import threading
        def burn():
            while True:
                pass
        for _ in range(2):
            threading.Thread(target=burn, daemon=True).start()
        burn()
    """, cpu_s=0.5)
    assert result.killed_reason == "cpu" and result.cpu_s >= 0.5


def test_a_signal_the_program_sends_itself_is_its_own():
    result = sb("import os, signal; os.kill(os.getpid(), signal.SIGXCPU)", cpu_s=1)
    assert result.killed_reason == "signal:24"


def test_a_childs_oom_kill_is_not_the_programs(mode):
    if not ROOT:
        pytest.skip("needs a cgroup, which needs root here")
    result = sb("""
        import subprocess, sys
        child = subprocess.run([sys.executable, "-c", "x = bytearray(200 << 20)"])
        print(child.returncode)
        sys.exit(3)
    """, memory_mb=96)
    assert result.stdout.strip() == "-9"  # the kernel's OOM killer took the child
    assert result.exit_code == 3 and result.killed_reason is None


def test_an_oom_kill_of_the_program_itself_is_memory():
    if not ROOT:
        pytest.skip("needs a cgroup, which needs root here")
    result = sb("x = bytearray(200 << 20)", memory_mb=96)
    assert result.killed_reason == "memory"


# --- 7. the neighbours' page cache -------------------------------------------------------------------

def _resident_bytes(path: str) -> int:
    done = subprocess.run(["fincore", "--bytes", "--noheadings", "--output", "RES", path],
                          capture_output=True, text=True, check=True)
    return int(done.stdout.split()[0])


def test_a_program_cannot_drop_shared_libraries_from_the_page_cache(mode):
    # Before: looping posix_fadvise(DONTNEED) over the libraries slowed a neighbour's imports 2.9x.
    if not shutil.which("fincore"):
        pytest.skip("util-linux fincore is not installed")
    import numpy

    library = next(Path(numpy.__file__).parent.rglob("_multiarray_umath*.so"))
    Path(library).read_bytes()
    before = _resident_bytes(str(library))
    result = sb(f"""
        import mmap, os, pathlib
        import numpy
        path = next(pathlib.Path(numpy.__file__).parent.rglob("_multiarray_umath*.so"))
        fd = os.open(path, os.O_RDONLY)
        os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)
        pages = mmap.mmap(fd, 0, prot=mmap.PROT_READ)
        for advice in ({seccomp.MADV_COLD}, {seccomp.MADV_PAGEOUT}):
            pages.madvise(advice)
        os.sync()
        print("advised")
    """)
    assert result.ok and result.stdout == "advised\n", result.stderr
    assert _resident_bytes(str(library)) >= before * 0.9


def test_the_probe_does_evict_outside_the_sandbox(tmp_path):
    """The control: the same advice, unsandboxed, on a file of our own, does drop its pages."""
    if not shutil.which("fincore"):
        pytest.skip("util-linux fincore is not installed")
    path = Path(tempfile.mkdtemp(prefix="csp-test-cache-", dir="/var/lib" if os.access("/var/lib", os.W_OK)
                                 else None)) / "blob"
    try:
        path.write_bytes(os.urandom(4 << 20))
        fd = os.open(path, os.O_RDONLY)
        os.fsync(fd)
        os.read(fd, 4 << 20)
        os.posix_fadvise(fd, 0, 0, os.POSIX_FADV_DONTNEED)
        os.close(fd)
        assert _resident_bytes(str(path)) < (1 << 20)
    finally:
        shutil.rmtree(path.parent, ignore_errors=True)



# --- 8. the network namespaces the spawner keeps (made once, one program at a time) -----------------

def test_concurrent_programs_cannot_reach_each_other(mode):
    name = f"csp-test-{secrets.token_hex(4)}"
    listener = f"""
        import socket, time
        abstract = socket.socket(socket.AF_UNIX)
        abstract.bind("\\0{name}")
        abstract.listen()
        tcp = socket.create_server(("127.0.0.1", 47321))
        start = time.time()
        time.sleep(2)
        print(start, time.time())
    """
    outcome: list[sandbox.Execution] = []
    thread = threading.Thread(target=lambda: outcome.append(sb(listener, timeout_s=10)))
    thread.start()
    probe = sb(f"""
        import socket, time
        time.sleep(0.7)
        tried = []
        for _ in range(20):  # while the listener is up (the test checks the times)
            tried.append(time.time())
            for address, family in (("\\0{name}", socket.AF_UNIX), (("127.0.0.1", 47321), socket.AF_INET)):
                try:
                    socket.socket(family).connect(address)
                    print("reached")
                except OSError as error:
                    pass
            time.sleep(0.05)
        print(*tried)
    """)
    thread.join()
    assert outcome[0].ok and probe.ok, (outcome[0].stderr, probe.stderr)
    listening_from, listening_to = map(float, outcome[0].stdout.split())
    assert "reached" not in probe.stdout
    assert any(listening_from < float(t) < listening_to for t in probe.stdout.split())  # tried while it listened


def test_nothing_a_program_bound_is_left_for_the_next(mode):
    bind = """
        import socket
        server = socket.socket(socket.AF_UNIX)
        server.bind("\\0csp-test-left")
        tcp = socket.create_server(("127.0.0.1", 47322))
        print("bound")
    """
    assert [sb(bind).stdout for _ in range(3)] == ["bound\n"] * 3  # each finds the names free again


# --- 6. the interpreter: each call its own output, nothing replayed ----------------------------------

LEFTOVER = '''
import json, os, socket, time
if os.fork() == 0:  # left behind: once call 1 is over, writes everywhere it can and submits on every socket
    import select
    over = select.poll()
    over.register(1, select.POLLERR)
    over.poll(5000)  # call 1's pipe has no reader any more
    for _ in range(200):
        for fd in range(0, 64):
            try:
                os.write(fd, b"FORGED\\n")
            except OSError:
                pass
            try:
                sock = socket.socket(fileno=os.dup(fd))
                payload = os.memfd_create("forged")
                os.write(payload, json.dumps({"answer": "FORGED"}).encode())
                socket.send_fds(sock, [b'{"submit": true}'], [payload])
            except OSError:
                pass
        time.sleep(0.01)
    os._exit(0)
driver = os.getppid()
seen = {}
for name in ("mem", "environ", "fd"):
    try:
        (os.listdir if name == "fd" else lambda p: open(p, "rb").read(1))(f"/proc/{driver}/{name}")
        seen[name] = "read"
    except OSError as error:
        seen[name] = type(error).__name__
seen["marker in main.py"] = "csp-call-" in open("/tmp/work/main.py").read() if os.path.exists("/tmp/work/main.py") else None
print(json.dumps(seen))
'''


@pytest.fixture
def interp() -> Iterator[sandbox.SandboxInterpreter]:
    interpreter = sandbox.SandboxInterpreter(config=sandbox.SandboxConfig(timeout_s=10))
    yield interpreter
    interpreter.shutdown()


def test_a_cell_cannot_reach_a_later_calls_marker_or_output(interp):
    # Before: cell 1, replayed in call 2, read call 2's marker from main.py and wrote a forged SUBMIT.
    seen = json.loads(interp.execute(LEFTOVER))
    assert {seen[name] for name in ("mem", "environ", "fd")} == {"PermissionError"}  # the driver is not dumpable
    assert not seen["marker in main.py"]
    assert interp.execute("import time; time.sleep(0.3); print('two')") == "two\n"
    assert interp.execute("print('three')") == "three\n"


def test_each_cell_runs_once_and_its_state_stays(interp):
    interp.execute("open('/tmp/ran', 'a').write('x')\ncount = 1")
    interp.execute("count += 1")
    assert interp.execute("print(open('/tmp/ran').read(), count)") == "x 2\n"  # replay would give 'xx 1'


def test_a_cell_that_kills_the_driver_loses_the_session_only(interp):
    from dspy.primitives.code_interpreter import CodeExecutionError

    interp.execute("x = 1")
    with pytest.raises(CodeExecutionError):
        interp.execute("import os, signal; os.kill(os.getppid(), signal.SIGKILL)")
    assert interp.execute("print('fresh', 'x' in globals())") == "fresh False\n"
