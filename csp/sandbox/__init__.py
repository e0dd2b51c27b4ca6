"""Run untrusted, LLM-written Python programs isolated, limited and cheaply.

Mechanism (chosen once per process by `isolation_mode()`, strongest first; `isolation_label()` is
what results record):

* ``bwrap`` (bubblewrap): new network, pid, ipc and uts namespaces; only the system runtime is
  visible (/usr, the loader's and clock's /etc files, the base interpreter at /opt/python and the
  programs' venv at /opt/venv with the allow-listed libraries of `site.ALLOWED`); never the checkout,
  this project's virtualenv, homes or `/`. /tmp and /dev/shm are one private tmpfs bounded in bytes
  and inodes. Root: a fresh unprivileged uid per program.
* ``unshare`` (util-linux): no network, own pid and IPC namespaces.
* ``subprocess``: no namespaces of its own.

As root both fallbacks run the program under a fresh uid in a file system the spawner builds in a
mount namespace of its own (every top-level folder but the system runtime's hidden, /etc and /dev
rebuilt, one bounded tmpfs at /tmp, /var/tmp and /dev/shm holding the work dir), with their own network
and IPC namespaces; a loud warning is logged. Without root they leave the harness open (same uid, the
host's files and unix sockets in view), so `checked_mode()` refuses them unless accepted by name
(`allow_unsafe_mode`, the run's ``sandbox.allow_unsafe_mode``), and `isolation_label()` then says
``unsafe``.

Every backend: a per-program cgroup where the host allows one (`cgroups`: memory including shared
pages, and processes, for the whole tree); the seccomp filter of `seccomp`; a minimal environment
(the spawner's too); programs are started by a small spawner process (``_spawn_server.py``) and run
under a supervisor (``_supervisor.py``) that reports the program's own wait status and rusage and
kills everything it started; rlimits on CPU time, open files and file size (and on memory and
processes per process when there is no cgroup); a wall-clock timeout; stdout and stderr captured
without deadlock, each capped (head and tail kept, with an explicit truncation marker); stdin empty
(EOF) unless given. `killed_reason` names a limit only when the sandbox's own enforcement ended the
program (see runner._reason). Sockets of families outside the seccomp allow-list cannot be made.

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
