"""Hostile and ordinary programs in csp.sandbox: each is contained, reported, and leaves the host unharmed."""

from __future__ import annotations

import os
import socket
import textwrap
import threading
import time
from pathlib import Path

import pytest

from csp import sandbox
from csp.sandbox import Execution, isolation, run

STRONG = sandbox.isolation_mode() == "bwrap"
needs_bwrap = pytest.mark.skipif(not STRONG, reason="needs bubblewrap isolation")
CHECKOUT = Path(__file__).resolve().parent.parent


def sb(code: str, **kwargs) -> Execution:
    kwargs.setdefault("timeout_s", 3)
    return run(textwrap.dedent(code), **kwargs)


def pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    status = Path(f"/proc/{pid}/status")
    return status.exists() and "State:\tZ" not in status.read_text()


# --- ordinary programs -------------------------------------------------------------------------

def test_prints_a_plan():
    result = sb("plan = [('pick', 'a'), ('place', 'a', 'b')]\nfor step in plan:\n    print(*step)\n")
    assert result.ok and result.stdout == "pick a\nplace a b\n"
    assert result.isolation == sandbox.isolation_mode()
    assert result.wall_s > 0 and result.peak_memory_mb > 1


def test_planning_libraries_import():
    result = sb("""
        import numpy, scipy.optimize, networkx as nx, shapely.geometry as g, heapq, itertools, collections
        import pandas
        from ortools.sat.python import cp_model
        print(nx.shortest_path(nx.path_graph(4), 0, 3), numpy.arange(3).sum(), g.Point(0, 0).buffer(1).area > 3)
    """, timeout_s=20)
    assert result.ok, result.stderr
    assert result.stdout.strip() == "[0, 1, 2, 3] 3 True"
    assert result.cpu_s > 0.05  # rusage reaches the program, not just the launcher


def test_peak_memory_is_the_programs_own():
    small = sb("pass")
    big = sb("x = b'x' * (200 << 20)")
    assert big.ok and big.peak_memory_mb >= 200
    assert small.peak_memory_mb < 60  # not this (much larger) test process's footprint


def test_exception_gives_stderr_and_exit_code():
    result = sb("raise ValueError('no plan found')")
    assert result.exit_code == 1 and not result.ok
    assert "ValueError: no plan found" in result.stderr and result.killed_reason is None


def test_stdin_and_files_are_given_to_the_program():
    result = sb("import json; print(input(), json.load(open('data/inst.json'))['n'])", stdin="hello\n",
                files={"data/inst.json": '{"n": 3}'})
    assert result.ok and result.stdout == "hello 3\n"


def test_reading_stdin_when_none_is_given_sees_eof():
    result = sb("import sys; print(repr(sys.stdin.read()))")
    assert result.ok and result.stdout == "''\n" and result.wall_s < 2.5


# --- time and resources ------------------------------------------------------------------------

def test_infinite_loop_is_stopped_by_the_cpu_limit():
    result = sb("while True: pass", timeout_s=20, cpu_s=1)
    assert result.killed_reason == "cpu" and not result.ok and not result.timed_out
    assert 0.9 <= result.cpu_s < 1.5


def test_sleep_past_the_limit_times_out():
    result = sb("import time; print('started', flush=True); time.sleep(30)", timeout_s=1)
    assert result.timed_out and result.killed_reason == "timeout"
    assert result.stdout == "started\n" and 1 <= result.wall_s < 2.5


def test_memory_bomb_is_refused():
    result = sb("x = bytearray(4 << 30)\nprint('allocated')", memory_mb=512)
    assert result.killed_reason == "memory" and "allocated" not in result.stdout


def test_fork_bomb_is_contained():
    result = sb("""
        import os
        while True:
            try:
                os.fork()
            except OSError:
                pass
    """, timeout_s=2)
    assert not result.ok and result.killed_reason in {"timeout", "cpu", "processes"}
    assert os.fork  # the host can still fork: run an ordinary program right after
    assert sb("print('fine')").stdout == "fine\n"


def test_filling_the_disk_stops_at_the_limits():
    result = sb("""
        import os
        n = 0
        try:
            with open('big', 'wb') as f:
                while True:
                    f.write(b'x' * (1 << 20)); f.flush(); n += 1
        except OSError as e:
            print('stopped', n, type(e).__name__)
    """, timeout_s=5)
    assert "stopped" in result.stdout or result.killed_reason == "signal:25", result
    written = int(result.stdout.split()[1]) if "stopped" in result.stdout else 0
    assert written <= 256


def test_printing_100_mb_is_capped_with_a_marker():
    result = sb("import sys\nfor _ in range(100): sys.stdout.write('y' * (1 << 20))\nprint('END')", timeout_s=10)
    assert result.stdout_truncated and "bytes of stdout truncated]" in result.stdout
    assert len(result.stdout) < (1 << 20) + 200
    assert result.killed_reason == "output"


def test_large_but_allowed_output_keeps_head_and_tail():
    result = sb("print('HEAD'); print('z' * (3 << 20)); print('<<<answer>>>')", timeout_s=10)
    assert result.ok and result.stdout_truncated
    assert result.stdout.startswith("HEAD") and result.stdout.rstrip().endswith("<<<answer>>>")


# --- escape attempts ---------------------------------------------------------------------------

def left_of(uid: int) -> list[int]:
    """Live processes of a run's own uid (as root every run has a fresh one)."""
    return [p for p in isolation._processes(uid) if isolation._alive(p)]


def test_background_daemon_does_not_outlive_the_run():
    result = sb("""
        import os, time
        if os.fork() == 0:
            os.setsid()
            if os.fork() == 0:
                time.sleep(30)
                os._exit(0)
            os._exit(0)
        time.sleep(0.3)
        print(os.getuid())
    """)
    assert result.exit_code == 0, result.stderr
    assert os.geteuid() != 0 or left_of(int(result.stdout)) == []  # gone when run() returns, no waiting


def test_children_still_running_at_the_timeout_are_killed():
    result = sb("""
        import multiprocessing, os, subprocess, sys, time
        def late():
            time.sleep(30)
        if __name__ == '__main__':
            multiprocessing.Process(target=late, daemon=False).start()
            subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(30)'])
            print(os.getuid(), flush=True)
            time.sleep(60)
    """, timeout_s=1.5)
    assert result.timed_out, result.stderr
    assert os.geteuid() != 0 or left_of(int(result.stdout)) == []


def test_grandchild_pid_is_dead_after_timeout():
    result = sb("""
        import subprocess, sys, time
        p = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(60)'])
        print(p.pid, flush=True)
        time.sleep(60)
    """, timeout_s=1.5)
    assert result.timed_out, result.stderr
    if not STRONG:  # a host pid: check it directly
        time.sleep(0.2)
        assert not pid_alive(int(result.stdout.split()[0]))


@needs_bwrap
def test_no_network_even_to_a_local_server():
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen()
    port = server.getsockname()[1]
    accepted: list[object] = []
    server.settimeout(3)
    thread = threading.Thread(target=lambda: accepted.append(_accept(server)), daemon=True)
    thread.start()
    result = sb(f"""
        import socket
        try:
            socket.create_connection(('127.0.0.1', {port}), timeout=1)
            print('connected')
        except OSError as e:
            print('refused', type(e).__name__)
    """)
    thread.join()
    server.close()
    assert result.stdout.startswith("refused") and accepted == [None]


def _accept(server: socket.socket):
    try:
        return server.accept()
    except OSError:
        return None


def test_api_keys_do_not_reach_the_program(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-secret")
    monkeypatch.setenv("GITHUB_TOKEN", "ghp-secret")
    result = sb("import os, json; print(json.dumps(dict(os.environ)))")
    assert result.ok and "secret" not in result.stdout
    assert "OPENAI_API_KEY" not in result.stdout and "GITHUB_TOKEN" not in result.stdout


@needs_bwrap
def test_checkout_and_home_are_not_writable():
    target = CHECKOUT / "sandbox-escape.txt"
    home = Path.home() / "sandbox-escape.txt"
    beside = CHECKOUT.parent / "sandbox-escape-beside.txt"
    result = sb(f"""
        import os
        import sys
        for path in [{str(target)!r}, {str(home)!r}, sys.prefix + '/x', {str(beside)!r}]:
            try:
                open(path, 'w').write('pwned')
                print('wrote', path)
            except OSError as e:
                print('denied', type(e).__name__)
    """)
    lines = result.stdout.splitlines()
    # The checkout, HOME and the interpreter's prefix are read-only inside the sandbox.
    assert [line.split()[0] for line in lines[:3]] == ["denied"] * 3, result.stdout
    # Beside the checkout the write is either refused or lands on the sandbox's private /tmp
    # (when the checkout itself lives under /tmp); either way the host never sees it.
    assert not target.exists() and not home.exists() and not beside.exists()


@needs_bwrap
def test_host_home_secrets_are_hidden():
    secret_dir = Path.home()
    names = sorted(p.name for p in secret_dir.iterdir() if p.name.startswith("."))[:5]
    result = sb(f"import os; print(sorted(os.listdir({str(secret_dir)!r})))")
    visible = result.stdout
    assert all(f"'{n}'" not in visible for n in names if n not in {".pyenv", ".local", ".cache"})


def test_killing_the_parent_leaves_the_host_fine():
    result = sb("import os, signal; os.kill(os.getppid(), signal.SIGKILL); import time; time.sleep(5)")
    assert not result.ok
    assert result.wall_s < 3.5
    assert sb("print(2 + 2)").stdout == "4\n"


# --- concurrency -------------------------------------------------------------------------------

def test_concurrency_is_bounded_across_threads():
    old = sandbox.concurrency()
    sandbox.set_concurrency(2)
    try:
        from concurrent.futures import ThreadPoolExecutor
        start = time.monotonic()
        with ThreadPoolExecutor(6) as pool:
            results = list(pool.map(lambda i: sb(f"import time; time.sleep(0.4); print({i})"), range(6)))
        elapsed = time.monotonic() - start
    finally:
        sandbox.set_concurrency(old)
    assert [r.stdout.strip() for r in results] == [str(i) for i in range(6)]
    assert elapsed >= 3 * 0.4  # six 0.4 s programs two at a time take at least three rounds


def test_async_variant():
    import asyncio

    async def main():
        return await asyncio.gather(*(sandbox.run_async(f"print({i})", timeout_s=3) for i in range(3)))

    assert [r.stdout for r in asyncio.run(main())] == ["0\n", "1\n", "2\n"]


def test_bad_file_name_is_rejected():
    with pytest.raises(ValueError, match="relative"):
        run("pass", files={"../escape.py": ""})
