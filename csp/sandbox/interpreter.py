"""DSPy's CodeInterpreter protocol and a `python` tool, both backed by the sandbox."""

from __future__ import annotations

import json
import weakref
from collections.abc import Callable
from typing import Any

import dspy
from dspy.primitives.code_interpreter import CodeExecutionError, CodeInterpreterError, FinalOutput

from csp.sandbox.models import SandboxConfig
from csp.sandbox.runner import run
from csp.sandbox.session import Session
from csp.sandbox.site import ALLOWED


class SandboxInterpreter:
    """A `dspy.primitives.CodeInterpreter` whose cells run in one sandboxed session (host tools unsupported).

    Each cell runs once, in the state the earlier ones left (csp.sandbox.session): nothing is replayed,
    and what a call returns is what its own cell printed or submitted, read by the session's driver from
    that call's own pipes. A cell that fails leaves what it did (as in any REPL); one that is killed (a
    timeout, a limit, a signal) takes the state with it, and the next call starts afresh."""

    def __init__(self, tools: dict[str, Callable[..., Any]] | None = None, config: SandboxConfig | None = None):
        self._tools = dict(tools or {})
        self.config = config or SandboxConfig()
        self._variables: dict[str, Any] = {}
        self._session: Session | None = None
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
            json.dumps(merged)
        except TypeError as error:
            raise CodeInterpreterError(f"variables must be JSON-serialisable: {error}") from None
        if self._session is None or self._session.ended is not None:
            self._session = Session(self.config)
            weakref.finalize(self, self._session.close)  # an interpreter dropped without shutdown() ends its session
        result = self._session.call(code, merged)
        if result.status == "lost":
            ended = self._session.ended
            self._session = None
            if ended is not None and ended.killed_reason == "start":
                raise CodeInterpreterError(ended.stderr)
            detail = (ended.stderr.strip()[-4000:] if ended else "") or "the sandboxed session ended"
            raise CodeExecutionError(f"{detail} (lost, {ended.killed_reason if ended else 'no reply'})")
        if result.status != "ok":
            detail = result.stderr.strip()[-4000:] or f"killed: {result.status}"
            raise CodeExecutionError(f"{detail} ({result.status})")
        self._variables = merged
        if result.submitted is not None:
            try:
                return FinalOutput(json.loads(result.submitted))
            except (ValueError, RecursionError):  # RecursionError: a deeply nested value
                raise CodeExecutionError(f"SUBMIT's value could not be read back ({result.submitted_bytes} "
                                         "characters)") from None
        if result.submitted_bytes:
            raise CodeExecutionError(f"SUBMIT's value could not be read back ({result.submitted_bytes} characters, "
                                     f"over the output cap of {self.config.output_cap_bytes})")
        return result.stdout or None

    def shutdown(self) -> None:
        if self._session is not None:
            self._session.close()
            self._session = None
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
