"""Run untrusted, LLM-written Python programs isolated, limited and cheaply.

Mechanism (chosen once per process by `isolation_mode()`, strongest first):

* ``bwrap`` (bubblewrap, Debian package ``bubblewrap``): new network, pid, ipc and uts namespaces
  (no network at all, not even loopback); the host root bound read-only; empty tmpfs over /tmp,
  /var/tmp, /run (no host sockets) and the user's home (no dotfile secrets), with the interpreter,
  virtualenv and this checkout bound back read-only; the working directory and HOME is
  ``/tmp/work`` inside a private size-limited tmpfs that vanishes with the run. When started as root
  the program is dropped to a fresh unprivileged uid per concurrent slot (``setpriv``) with no
  capabilities, so the process-count limit holds. The pid namespace dies with its init, so
  daemons and grandchildren die when the program ends or is killed.
* ``unshare`` (util-linux): no network and an own pid namespace, but the host filesystem stays
  visible and writable to the program. A loud warning is logged.
* ``subprocess``: rlimits and process-group kill only. A loud warning is logged.

Every backend: programs are started by a small helper process (``_spawn_server.py``) so the
peak-memory figure from ``wait4`` is the program's own rather than this (large) process's; the
environment is replaced (PATH, LANG, HOME, PYTHONHASHSEED=0, PYTHONPATH to
this checkout, single-threaded BLAS; no API keys or tokens); rlimits on CPU time, address space,
processes, open files and file size (set by the spawner just before exec); a wall-clock timeout that kills the
whole process group; stdout and stderr captured without deadlock, each capped (head and tail kept,
with an explicit truncation marker); stdin empty (EOF) unless given. Under bwrap the program is the pid namespace's init, so
killing it (timeout, limits, or a program that kills "its parent") ends everything it started. The interpreter is this process's
own (``sys.executable``), so numpy, scipy, networkx, shapely, ortools and ``csp`` import inside.

Not isolated: the program can read world-readable host files outside the masked directories, and
uses CPU and memory within its limits; the tmpfs counts against host RAM (``disk_mb``).
Force a backend with ``CSP_SANDBOX=bwrap|unshare|subprocess``.
"""

from typing import Any

from csp.sandbox.isolation import isolation_label, isolation_mode
from csp.sandbox.models import Execution, SandboxConfig
from csp.sandbox.runner import concurrency, run, run_async, set_concurrency

__all__ = ["Execution", "SandboxConfig", "SandboxInterpreter", "concurrency", "isolation_label", "isolation_mode",
           "python_tool",
           "run", "run_async", "set_concurrency"]


def __getattr__(name: str) -> Any:
    # DSPy is heavy to import; load the interpreter wrapper only when asked for.
    if name in {"SandboxInterpreter", "python_tool"}:
        from csp.sandbox import interpreter

        return getattr(interpreter, name)
    raise AttributeError(name)
