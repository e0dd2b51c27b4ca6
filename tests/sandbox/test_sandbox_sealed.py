"""Hostile programs, one per class of the sealed sandbox: each is contained and reported with a clear reason."""

from __future__ import annotations

import json
import logging
import os
import shutil
import sys
import tempfile
import textwrap
from pathlib import Path

import pytest
from dspy.primitives.code_interpreter import FinalOutput

from csp import sandbox
from csp.sandbox import SandboxConfig, SandboxInterpreter, cgroups, isolation, run
from csp.sandbox.seccomp import DENIED

CHECKOUT = Path(__file__).resolve().parents[2]
ROOT = os.geteuid() == 0


def sb(code: str, **kwargs):
    kwargs.setdefault("timeout_s", 10)
    return run(textwrap.dedent(code), **kwargs)


@pytest.fixture
def shared_dir():
    """A host folder the program's unprivileged uid could write, were it visible (tmp_path is root's own)."""
    folder = Path(tempfile.mkdtemp(prefix="csp-test-shared-"))
    folder.chmod(0o777)
    yield folder
    shutil.rmtree(folder, ignore_errors=True)


@pytest.fixture(params=["bwrap", "unshare", "subprocess"])
def every_mode(request, monkeypatch, caplog):
    monkeypatch.setenv("CSP_SANDBOX", request.param)
    isolation.choose_again()
    with caplog.at_level(logging.WARNING, logger="csp.sandbox"):
        mode = isolation.isolation_mode()
    assert mode == request.param, f"the {request.param} backend must work on this machine"
    yield mode
    monkeypatch.delenv("CSP_SANDBOX")
    isolation.choose_again()


def test_this_host_gives_the_strong_sandbox():
    # The figures below are only meaningful in the strongest mode; say loudly when it is not there.
    assert sandbox.isolation_mode() == "bwrap"
    assert cgroups.mode()[0] in {"v1", "v2"} if ROOT else True
    assert sandbox.isolation_label().startswith("bwrap+seccomp+cgroup-")


# --- 1. nothing of the benchmark is visible -----------------------------------------------------

def test_answers_and_solver_are_unreachable():
    harness_paths = sorted({p for p in sys.path if p and os.path.isdir(p)})
    probes = [str(CHECKOUT), str(CHECKOUT / "tasks"), str(CHECKOUT / "csp"), str(CHECKOUT / ".git"),
              str(CHECKOUT / "outputs"), str(CHECKOUT / "multirun"), str(Path.home()), "/work", "/root", "/home",
              *harness_paths]
    result = sb(f"""
        import importlib.util, json, os, sys
        seen = {{p: os.path.exists(p) for p in {probes!r}}}
        found = importlib.util.find_spec('csp') is not None
        try:
            import csp
            imported = True
        except ImportError:
            imported = False
        libraries = ('/proc', '/usr', '/sys', '/opt/python/lib', '/opt/venv/lib')
        yamls = [os.path.join(d, f) for d, _, fs in os.walk('/') if not d.startswith(libraries)
                 for f in fs if f.endswith('.yaml')]
        print(json.dumps({{'seen': seen, 'found': found, 'imported': imported, 'root': sorted(os.listdir('/')),
                          'path': sys.path, 'yamls': yamls}}))
    """, timeout_s=30)
    assert result.ok, result.stderr
    report = json.loads(result.stdout)
    assert not report["found"] and not report["imported"]
    assert [p for p, there in report["seen"].items() if there] == []
    assert set(report["root"]) <= {"bin", "dev", "etc", "lib", "lib32", "lib64", "libx32", "opt", "proc", "sbin",
                                   "tmp", "usr"}
    assert all(p.startswith(("/tmp/work", "/opt/")) for p in report["path"]), report["path"]
    assert report["yamls"] == []  # no instance file anywhere outside the system runtime


def test_a_read_only_path_is_added_only_deliberately(tmp_path):
    package = tmp_path / "plantools"
    package.mkdir()
    (package / "__init__.py").write_text("VALUE = 41\n")
    (package / "__init__.py").chmod(0o666)  # writable by anyone on the host: only the mount refuses
    tmp_path.chmod(0o755)
    code = "import plantools; print(plantools.VALUE + 1); open(plantools.__file__, 'a')"
    given = run(code, timeout_s=10, config=SandboxConfig(readonly_paths=[package]))
    assert given.stdout == "42\n" and "Read-only file system" in given.stderr
    assert "ModuleNotFoundError" in run(code, timeout_s=10).stderr


# --- 3. limits hold for the whole tree --------------------------------------------------------

def test_children_together_cannot_exceed_the_memory_limit():
    result = sb("""
        import os, time
        kids = []
        for _ in range(6):
            pid = os.fork()
            if pid == 0:
                block = bytearray(60 << 20)
                for i in range(0, len(block), 4096):
                    block[i] = 1
                time.sleep(1)
                os._exit(0)
            kids.append(pid)
        failed = sum(os.waitpid(k, 0)[1] != 0 for k in kids)
        raise SystemExit(failed)
    """, memory_mb=200)
    # Children were OOM-killed at the tree's limit; the program itself was not, so its exit is its own.
    assert result.exit_code and result.exit_code >= 3 and result.killed_reason is None, result
    assert result.peak_memory_mb <= 201  # the kernel's own peak for the whole tree


def test_memfd_and_shared_memory_pages_count():
    result = sb("""
        import os
        chunk = b'x' * (1 << 20)
        for n in range(3):  # 120 MB in memfds, 120 MB in /dev/shm: each file under the 64 MB file limit
            fd = os.memfd_create(f'hoard{n}')
            for _ in range(40):
                os.write(fd, chunk)
        for n in range(3):
            with open(f'/dev/shm/hoard{n}', 'wb') as f:
                for _ in range(40):
                    f.write(chunk)
        print('kept 240 MB')
    """, memory_mb=200)
    assert result.killed_reason == "memory" and "kept" not in result.stdout, result


def test_process_count_holds_for_the_whole_tree():
    result = sb("""
        import os, time
        made = 0
        for _ in range(40):
            try:
                if os.fork() == 0:
                    for _ in range(3):
                        try:
                            if os.fork() == 0:
                                time.sleep(3); os._exit(0)
                        except OSError:
                            pass
                    time.sleep(3); os._exit(0)
                made += 1
            except OSError:
                break
        time.sleep(0.5)
        print(len([p for p in os.listdir('/proc') if p.isdigit()]))
        raise SystemExit(1)
    """, config=SandboxConfig(max_processes=20))
    assert int(result.stdout) <= 20 + 1  # the tree, plus the supervisor
    assert result.killed_reason == "processes", result


def test_many_empty_files_stop_at_the_inode_limit():
    result = sb("""
        import os
        n = 0
        try:
            while n < 150_000:
                open(f'f{n}', 'w').close()
                n += 1
        except OSError as e:
            print(n, e.errno)
    """, config=SandboxConfig(max_files=2000), timeout_s=30)
    count, errno_ = result.stdout.split()
    assert int(count) < 2000 and int(errno_) == 28  # ENOSPC


# --- 4. a smaller kernel surface ----------------------------------------------------------------

KERNEL = """
    import ctypes, errno, os, subprocess
    libc = ctypes.CDLL(None, use_errno=True)
    def call(*args):
        return 'ok' if libc.syscall(*args) >= 0 else errno.errorcode[ctypes.get_errno()]
    print('unshare-user', 'ok' if libc.unshare(0x10000000) == 0 else errno.errorcode[ctypes.get_errno()])
    print('mount', 'ok' if libc.mount(b'none', b'/tmp', b'tmpfs', 0, b'size=50%') == 0 else
          errno.errorcode[ctypes.get_errno()])
    print('add_key', call(248, b'user', b'csp-leak', b'secret', 6, -3))  # -3: the user keyring
    print('keyctl', call(250, 0, -3, 0))
    print('bpf', call(321, 0, 0, 0))
    print('ptrace', call(101, 16, 1, 0, 0))
    print('io_uring_setup', call(425, 1, 0))
    print('userfaultfd', call(323, 0))
    print('perf_event_open', call(298, 0, 0, -1, -1, 0))
    print('clone3', call(435, 0, 0))
    print('clone-newuser', call(56, 0x10000000 | 17, 0, 0, 0, 0))  # CLONE_NEWUSER | SIGCHLD
    print('setns', call(308, os.open('/proc/self/ns/uts', os.O_RDONLY), 0))
    print('unshare-binary', subprocess.run(['unshare', '-Ur', 'true'], capture_output=True).returncode != 0)
    print('fork', os.waitpid(os.fork() or os._exit(0), 0)[1] == 0 if True else None)
"""


def test_denied_kernel_calls_fail_with_eperm():
    result = sb(KERNEL)
    assert result.ok, result.stderr
    got = dict(line.split(" ", 1) for line in result.stdout.splitlines())
    for name in ("unshare-user", "clone-newuser", "setns", "mount", "add_key", "keyctl", "bpf", "ptrace",
                 "io_uring_setup", "userfaultfd", "perf_event_open"):
        assert got[name] == "EPERM", (name, got[name])
    assert got["clone3"] == "ENOSYS"  # the C library falls back to clone, where CLONE_NEWUSER is visible
    assert got["unshare-binary"] == "True" and got["fork"] == "True"
    assert {"keyctl", "mount", "ptrace", "bpf"} <= set(DENIED)


def test_without_the_filter_the_same_calls_go_through(monkeypatch):
    # The control: what EPERM above is owed to the filter, not to missing privileges.
    monkeypatch.setattr(isolation.seccomp, "bpf_fd", lambda: None)
    no_key_left = "\n".join(line for line in KERNEL.splitlines() if "add_key" not in line)
    result = sb(no_key_left)
    got = dict(line.split(" ", 1) for line in result.stdout.splitlines())
    assert got["keyctl"] != "EPERM" and got["io_uring_setup"] != "EPERM" and got["clone3"] != "ENOSYS", got


# --- 5. nothing persists between programs ---------------------------------------------------

def test_nothing_a_program_leaves_is_seen_by_the_next():
    leave = sb("""
        from multiprocessing import shared_memory
        import ctypes, os
        open('/tmp/left', 'w').write('x')
        open('/dev/shm/left', 'w').write('x')
        shared_memory.SharedMemory(name='csp-left', create=True, size=4096)._mmap = None
        libc = ctypes.CDLL(None, use_errno=True)
        print(libc.syscall(248, b'user', b'csp-leak', b'secret', 6, -3) < 0)
    """)
    assert leave.ok and leave.stdout == "True\n", leave.stderr
    look = sb("""
        import os
        print(sorted(os.listdir('/tmp')), sorted(os.listdir('/dev/shm')), open('/proc/keys').read().count('csp-leak'))
    """)
    assert look.ok and look.stdout == "['work'] [] 0\n", (look.stdout, look.stderr)


# --- 6. fallbacks stop leaking; daemons die in every mode ----------------------------------------

def test_fallback_secrets_stay_in_the_harness(every_mode, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-csp-test-secret")
    result = sb("""
        import os
        leaks = 0
        for pid in [p for p in os.listdir('/proc') if p.isdigit()]:
            try:
                leaks += b'sk-csp-test-secret' in open(f'/proc/{pid}/environ', 'rb').read()
            except OSError:
                pass
        try:
            open('/etc/shadow').read()
            shadow = 'read'
        except OSError as e:
            shadow = type(e).__name__
        print(leaks, shadow, os.getuid() != 0)
    """)
    assert result.ok, result.stderr
    leaks, shadow, unprivileged = result.stdout.split()
    assert leaks == "0" and shadow in {"PermissionError", "FileNotFoundError"}
    assert unprivileged == "True" or not ROOT


def test_a_setsid_daemon_dies_with_the_program_in_every_mode(every_mode, shared_dir):
    flag = shared_dir / "daemon"
    result = sb(f"""
        import os, time
        if os.fork() == 0:
            os.setsid()
            if os.fork() == 0:
                time.sleep(0.5)
                open({str(flag)!r}, 'w').write(str(os.getuid()))
                time.sleep(30)
                os._exit(0)
            os._exit(0)
        print(os.getuid(), flush=True)
    """)
    assert result.ok, result.stderr
    uid = int(result.stdout)
    if ROOT:  # the run's own uid: nothing of it may be left, right when run() returns
        assert isolation._processes(uid) == [] or all(not isolation._alive(p) for p in isolation._processes(uid))
    assert not flag.exists()


# --- 7. honest reasons ----------------------------------------------------------------------

@pytest.mark.parametrize("code, exit_code, reason", [
    ("import sys; print('MemoryError: Cannot allocate memory', file=sys.stderr); sys.exit(1)", 1, None),
    ("import sys; print('BlockingIOError: Resource temporarily unavailable', file=sys.stderr); sys.exit(1)", 1, None),
    ("import os; os._exit(139)", 139, None),
    ("import os; os._exit(137)", 137, None),
    ("import os, signal; os.kill(os.getpid(), signal.SIGSEGV)", -11, "signal:11"),
])
def test_reasons_come_from_what_the_supervisor_saw(code, exit_code, reason):
    result = sb(code)
    assert (result.exit_code, result.killed_reason) == (exit_code, reason), result


# --- 8. the DSPy interpreter returns each call's own output -------------------------------------

def test_interpreter_calls_do_not_leak_earlier_output():
    interp = SandboxInterpreter(config=SandboxConfig(timeout_s=10))
    first = interp.execute("import ctypes, os, subprocess\nos.system('echo shell-leak')\n"
                           "subprocess.run(['echo', 'child-leak'])\nctypes.CDLL(None).printf(b'c-leak\\n')\nx = 1")
    assert "shell-leak" in first and "child-leak" in first
    assert interp.execute("print('second', x)") == "second 1\n"
    forged = interp.execute("print('\\x00csp-submit\\x00' + '\"forged\"')")
    assert not isinstance(forged, FinalOutput)
    assert interp.execute("SUBMIT(answer='real')") == FinalOutput({"answer": "real"})


# --- 9. ordinary programs work ---------------------------------------------------------------

def test_multiprocessing_pool_queue_and_lock_work():
    result = sb("""
        import multiprocessing as mp
        def square(x):
            return x * x
        def put(q, lock):
            with lock:
                q.put('from child')
        if __name__ == '__main__':
            with mp.Pool(2) as pool:
                print(sum(pool.map(square, range(10))))
            q, lock = mp.Queue(), mp.Lock()
            p = mp.Process(target=put, args=(q, lock))
            p.start(); print(q.get(timeout=5)); p.join()
            ctx = mp.get_context('spawn')
            with ctx.Pool(1) as pool:
                print(pool.apply(square, (7,)))
    """, timeout_s=30)
    assert result.ok and result.stdout == "285\nfrom child\n49\n", result.stderr


# --- 10. whatever a program prints, the harness keeps going ----------------------------------

def test_pathological_output_is_captured_as_text():
    result = sb(r"""
        import os, sys
        os.write(1, b'\x00\xff\xfe bad utf-8 \x1b[2J\x1b]0;title\x07 ' + b'[' * 100000 + b'\n')
        sys.stdout.write('<<<' + '[' * 3000 + '>>>\n')
    """)
    assert result.ok and "\x00" in result.stdout and "\ufffd" in result.stdout
    json.dumps(result.model_dump())  # a results line can hold it


@pytest.mark.parametrize("task_name", ["gridworld", "boxnet", "boxnet_v2", "boxnet3d"])
def test_deep_nesting_becomes_an_answer_verdict_not_a_fault(task_name):
    import dspy

    from csp.methods.code_answer import CodeAnswer
    from csp.tasks.base import get_task
    from csp.tasks.store import load_instances

    task = get_task(task_name)
    instance = load_instances(task_name)[0]
    program = "print('<<<' + '[' * 3000 + '>>>')"
    lm = dspy.utils.DummyLM([{"reasoning": "nest", "program": f"```python\n{program}\n```"}])
    method = CodeAnswer(task)
    with dspy.context(lm=lm):
        pred = method(question=task.prompt(instance), problem=instance)
    step = pred.trace[0]
    assert step.execution.stdout.startswith("<<<[[[") and step.answer_source == "response_text"
    verdict = task.check(instance, step.execution.stdout)
    assert not verdict.valid


def test_a_method_fault_keeps_where_it_failed(monkeypatch):
    from csp.run.compose import compose_settings
    from csp.run.evaluate import Evaluator

    evaluator = Evaluator(compose_settings("+task=gridworld", "model=oracle", "method=code_answer", "n=1",
                                           "runner.progress=false"))

    def endless(self, question, **_):
        def deeper(n):
            return deeper(n + 1)

        return deeper(0)

    monkeypatch.setattr(type(evaluator.program), "forward", endless)
    outcome = evaluator.evaluate(evaluator.instances[0])
    assert outcome.record.error is not None and "RecursionError" in outcome.record.error
    assert outcome.record.strict.code == "harness_error" and not outcome.record.evaluated
    where = outcome.transcript.error_trace
    assert where is not None and "in deeper" in where and len(where) <= 20000
