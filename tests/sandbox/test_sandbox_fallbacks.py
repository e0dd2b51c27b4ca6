"""The weaker backends still scrub, limit and kill, and announce themselves loudly."""

from __future__ import annotations

import logging
import os
import shutil
import socket
import tempfile
import time
from pathlib import Path

import pytest

from csp.sandbox import isolation, run


@pytest.fixture(params=["unshare", "subprocess"])
def forced(request, monkeypatch, caplog):
    monkeypatch.setenv("CSP_SANDBOX", request.param)
    isolation.choose_again()
    with caplog.at_level(logging.WARNING, logger="csp.sandbox"):
        mode = isolation.isolation_mode()
    yield mode, caplog.text
    monkeypatch.delenv("CSP_SANDBOX")
    isolation.choose_again()


@pytest.fixture
def shared_dir():
    """A host folder the program's unprivileged uid can write (pytest's tmp_path is private to root)."""
    folder = Path(tempfile.mkdtemp(prefix="csp-test-shared-"))
    folder.chmod(0o777)
    yield folder
    shutil.rmtree(folder, ignore_errors=True)


def test_fallback_warns_and_runs_ordinary_programs(forced):
    mode, warning = forced
    assert mode in {"unshare", "subprocess"} and "csp.sandbox" in warning
    if mode == "subprocess":
        assert "NO ISOLATION" in warning
    result = run("import numpy, os; print(numpy.arange(4).sum(), os.path.basename(os.getcwd())[:12])", timeout_s=20)
    assert result.ok and result.isolation == mode, result.stderr
    # As root the program works in /tmp/work on its own bounded tmpfs; otherwise in a host temp dir.
    assert result.stdout.startswith("6 work" if os.geteuid() == 0 else "6 csp-sandbox-")


def test_fallback_scrubs_environment_and_removes_its_dir(forced, monkeypatch):
    monkeypatch.setenv("ANTHROPIC_API_KEY", "sk-ant-secret")
    result = run("import os; print(os.getcwd()); print(sorted(os.environ))", timeout_s=5)
    cwd, names = result.stdout.splitlines()
    assert "ANTHROPIC_API_KEY" not in names and "secret" not in result.stdout
    assert not os.path.exists(cwd)


def test_fallback_kills_the_whole_group_at_timeout(forced, shared_dir):
    flag = shared_dir / "late"
    late = f"import time; time.sleep(4); open({str(flag)!r}, 'w').write('x')"
    result = run(f"import os, subprocess, sys, time\nsubprocess.Popen([sys.executable, '-c', {late!r}])\n"
                 "print(os.getuid(), flush=True)\ntime.sleep(30)", timeout_s=2)
    assert result.timed_out and result.killed_reason == "timeout"
    if os.geteuid() == 0:  # as root the fallbacks' /tmp is private, so the flag could never show: look for the uid
        uid = int(result.stdout)
        assert not [p for p in isolation._processes(uid) if isolation._alive(p)]
    time.sleep(3.5)
    assert not flag.exists()


def test_unshare_has_no_network(monkeypatch):
    monkeypatch.setenv("CSP_SANDBOX", "unshare")
    isolation.choose_again()
    server = socket.create_server(("127.0.0.1", 0))  # listening: a connection would succeed with network
    port = server.getsockname()[1]
    try:
        mode = isolation.isolation_mode()
        result = run(f"import socket\ntry:\n    socket.create_connection(('127.0.0.1', {port}), timeout=1)\n"
                     "    print('connected')\nexcept OSError as e:\n    print(type(e).__name__)", timeout_s=5)
    finally:
        server.close()
        isolation.choose_again()
    assert mode == "unshare", "unshare (util-linux) must work here: the fallback under test is unavailable"
    assert result.ok and result.stdout.strip() in {"OSError", "ConnectionRefusedError"}


def test_fallback_survives_a_program_killing_its_parent(forced):
    result = run("import os, signal, time; os.kill(os.getppid(), signal.SIGKILL); time.sleep(5)", timeout_s=2)
    # The parent is the supervisor under another uid: the kill is refused, or the run is reported as lost.
    assert not result.ok
    assert "PermissionError" in result.stderr if os.geteuid() == 0 else result.killed_reason is not None
    assert run("print(7)", timeout_s=5).stdout == "7\n"
