"""Run untrusted, LLM-written Python programs isolated, limited and cheaply.

Mechanism (chosen once per process by `isolation_mode()`, strongest first; `isolation_label()` is
what results record):

* ``bwrap`` (bubblewrap): new network, pid, ipc and uts namespaces; only the system runtime is
  visible (/usr, the loader's and clock's /etc files, the base interpreter at /opt/python and the
  programs' venv at /opt/venv with the allow-listed libraries of `site.ALLOWED`); never the checkout,
  this project's virtualenv, homes or `/`. /tmp and /dev/shm are one private tmpfs bounded in bytes
  and inodes. Root: a fresh unprivileged uid per program.
* ``unshare`` (util-linux): no network, own pid and IPC namespaces, but the host filesystem stays
  visible. A loud warning is logged.
* ``subprocess``: no namespaces of its own. A loud warning is logged.

In both fallbacks as root the spawner adds a mount, IPC and network namespace: the checkout, the
folder beside it, the harness's cwd, homes and /run are hidden, and /tmp, /var/tmp and /dev/shm are
private per run.

Every backend: a per-program cgroup where the host allows one (`cgroups`: memory including shared
pages, and processes, for the whole tree); the seccomp filter of `seccomp`; a minimal environment
(the spawner's too); programs are started by a small spawner process (``_spawn_server.py``) and run
under a supervisor (``_supervisor.py``) that reports the program's own wait status and rusage and
kills everything it started; rlimits on CPU time, open files and file size (and on memory and
processes per process when there is no cgroup); a wall-clock timeout; stdout and stderr captured
without deadlock, each capped (head and tail kept, with an explicit truncation marker); stdin empty
(EOF) unless given. `killed_reason` is read from the wait status and the cgroup's counters only.

How many programs run at once is bounded by a `SlotPool`: the process's (`set_concurrency`, default
the CPU count), or, inside `bounded_by(pool)`, a pool the caller owns (an evaluator's, per run).

Force a backend with ``CSP_SANDBOX=bwrap|unshare|subprocess``.
"""

from typing import Any

from csp.sandbox.isolation import (
    UnsafeSandbox,
    allow_unsafe_mode,
    checked_mode,
    isolation_label,
    isolation_mode,
    unsafe_reason,
)
from csp.sandbox.models import Execution, SandboxConfig, SandboxSettings
from csp.sandbox.runner import concurrency, run, run_async, set_concurrency
from csp.sandbox.slots import SlotPool, bounded_by, current_pool

__all__ = ["Execution", "SandboxConfig", "SandboxInterpreter", "SandboxSettings", "SlotPool", "UnsafeSandbox",
           "allow_unsafe_mode", "bounded_by", "checked_mode", "concurrency", "current_pool", "isolation_label",
           "isolation_mode", "python_tool", "run", "run_async", "set_concurrency", "unsafe_reason"]


def __getattr__(name: str) -> Any:
    # DSPy is heavy to import; load the interpreter wrapper only when asked for.
    if name in {"SandboxInterpreter", "python_tool"}:
        from csp.sandbox import interpreter

        return getattr(interpreter, name)
    raise AttributeError(name)
