"""DSPy's CodeInterpreter protocol and a `python` tool, both backed by the sandbox."""

from __future__ import annotations

import json
import secrets
from collections.abc import Callable
from typing import Any

import dspy
from dspy.primitives.code_interpreter import CodeExecutionError, CodeInterpreterError, FinalOutput

from csp.sandbox.models import SandboxConfig
from csp.sandbox.runner import run
from csp.sandbox.site import ALLOWED

# Each execute() is a fresh program that replays the earlier successful cells with their output
# discarded at file-descriptor level (print, os.system, subprocesses and C code alike): state persists
# as DSPy expects, at the price of re-running earlier work. SUBMIT's marker is new for every call, so
# an ordinary print cannot pass for a submission.
_DRIVER = """\
import json as _j, os as _o, sys as _s
_replaying = True
def SUBMIT(*args, **kwargs):
    if _replaying:
        return None
    value = kwargs if kwargs else (args[0] if len(args) == 1 else list(args))
    _s.stdout.write({marker!r} + _j.dumps(value) + "\\n")
    _s.stdout.flush()
    raise SystemExit(0)
for _k, _v in _j.loads({variables!r}).items():
    globals()[_k] = _v
_cells = _j.loads({cells!r})
if len(_cells) > 1:
    _saved = (_o.dup(1), _o.dup(2))
    _null = _o.open(_o.devnull, _o.O_WRONLY)
    _o.dup2(_null, 1)
    _o.dup2(_null, 2)
    import atexit as _ae
    _exits, _register = [], _ae.register
    def _recording(func, *args, **kwargs):
        _exits.append(func)
        return _register(func, *args, **kwargs)
    _ae.register = _recording
    for _n, _cell in enumerate(_cells[:-1]):
        exec(compile(_cell, f"<cell {{_n}}>", "exec"), globals())
    _ae.register = _register
    for _func in _exits:  # exit handlers of replayed cells would print into this call's output at exit
        if getattr(getattr(_func, "__code__", None), "co_filename", "").startswith("<cell"):
            _ae.unregister(_func)
    import ctypes as _ct
    _s.stdout.flush()
    _s.stderr.flush()
    _ct.CDLL(None).fflush(None)  # C stdio buffers of the replayed cells go to /dev/null too
    import threading as _t
    if _t.active_count() > 1:
        # A thread a replayed cell started would keep printing into this call's output (it shares the
        # fds): run this call's cell in a fork, which has no such thread, while they write to /dev/null.
        _child = _o.fork()
        if _child:
            _code = _o.waitstatus_to_exitcode(_o.waitpid(_child, 0)[1])
            if _code < 0:
                import signal as _sig
                _sig.signal(-_code, _sig.SIG_DFL)
                _o.kill(_o.getpid(), -_code)  # end as the cell did, so the supervisor sees the same signal
            _o._exit(_code)
    _o.dup2(_saved[0], 1)
    _o.dup2(_saved[1], 2)
    for _fd in (*_saved, _null):
        _o.close(_fd)
_replaying = False
exec(compile(_cells[-1], f"<cell {{len(_cells) - 1}}>", "exec"), globals())
"""


class SandboxInterpreter:
    """A `dspy.primitives.CodeInterpreter` whose every cell runs in `csp.sandbox` (host tools unsupported)."""

    def __init__(self, tools: dict[str, Callable[..., Any]] | None = None, config: SandboxConfig | None = None):
        self._tools = dict(tools or {})
        self.config = config or SandboxConfig()
        self._cells: list[str] = []
        self._variables: dict[str, Any] = {}
        self._started = False

    @property
    def tools(self) -> dict[str, Callable[..., Any]]:
        return self._tools

    def start(self) -> None:
        if self._tools:
            raise CodeInterpreterError("host tools cannot be called from inside the csp sandbox")
        self._started = True

    def execute(self, code: str, variables: dict[str, Any] | None = None) -> Any:
        if not self._started:
            self.start()
        compile(code, "<cell>", "exec")  # SyntaxError surfaces as DSPy expects, without a run
        merged = {**self._variables, **(variables or {})}
        try:
            variables_json = json.dumps(merged)
        except TypeError as error:
            raise CodeInterpreterError(f"variables must be JSON-serialisable: {error}") from None
        marker = f"\x00csp-submit-{secrets.token_hex(16)}\x00"
        program = _DRIVER.format(marker=marker, variables=variables_json, cells=json.dumps([*self._cells, code]))
        cfg = self.config
        result = run(program, config=cfg)
        if result.killed_reason == "start":
            raise CodeInterpreterError(result.stderr)
        if not result.ok:
            detail = result.stderr.strip()[-4000:] or f"killed: {result.killed_reason}"
            raise CodeExecutionError(f"{detail} (exit {result.exit_code}, {result.killed_reason or 'error'})")
        self._variables = merged
        stdout, _, submitted = result.stdout.partition(marker)
        if submitted:
            try:
                return FinalOutput(json.loads(submitted.splitlines()[0]))
            except (ValueError, IndexError, RecursionError):  # RecursionError: a deeply nested value
                # A submission cut by the output cap (or a marker printed by hand with junk after it) is
                # the program's error, never an exception that escapes into the harness.
                raise CodeExecutionError(f"SUBMIT's value could not be read back ({len(submitted)} characters"
                                         f"{', output truncated' if result.stdout_truncated else ''})") from None
        self._cells.append(code)
        return stdout or None

    def shutdown(self) -> None:
        self._cells.clear()
        self._variables.clear()
        self._started = False


def python_tool(config: SandboxConfig | None = None) -> dspy.Tool:
    """A `dspy.Tool` named `python`: runs a whole program in a fresh sandbox and returns what it printed."""
    cfg = config or SandboxConfig()

    def python(code: str) -> str:
        """Run a self-contained Python 3 program and return its stdout, stderr and exit status."""
        result = run(code, config=cfg)
        parts = [result.stdout]
        if result.stderr:
            parts.append(f"[stderr]\n{result.stderr}")
        if not result.ok:
            parts.append(f"[exit {result.exit_code}; {result.killed_reason or 'error'}]")
        return "\n".join(p for p in parts if p) or "[no output]"

    return dspy.Tool(python, name="python", desc="Run a self-contained Python 3 program in a sandbox "
                     f"({', '.join(ALLOWED)} available; no network; "
                     f"{cfg.timeout_s:g} s limit) and return what it printed.")
