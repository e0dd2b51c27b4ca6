"""A sandboxed Python session: one program kept running, each call's cell run once in its state (no replay)."""

from __future__ import annotations

import json
import os
import secrets
import threading
import time
from pathlib import Path
from typing import Any

from pydantic import BaseModel, Field

from csp.sandbox.isolation import checked_mode, isolation_mode
from csp.sandbox.models import Execution, SandboxConfig
from csp.sandbox.runner import Stream, run
from csp.sandbox.slots import current_pool

_DRIVER = Path(__file__).with_name("_repl.py").read_text()
_FILES = {"capture.py": Path(__file__).with_name("capture.py").read_text()}  # the driver's bounded captures
_GRACE_S = 10.0  # beyond a call's own limit, before the harness gives up on the driver and stops the session
_SESSION_S = 7 * 24 * 3600.0  # the program's own wall clock: the driver times each call, not the session


class CallResult(BaseModel):
    """What one call's cell did, as the driver read it from that call's own pipes."""

    stdout: str
    stderr: str
    status: str = Field(description="ok, error (an exception), exit:N, signal:N, timeout, cpu, or lost "
                                    "(the session ended before the call did)")
    submitted: str | None = Field(None, description="SUBMIT's value as JSON text, when the cell called it")
    submitted_bytes: int = 0
    stdout_truncated: bool = False
    restarted: bool = Field(False, description="the state was lost with the worker (killed, or it ended itself)")


class Session:
    """One sandboxed program running `_repl.py`, fed one request line per call; thread-safe, one call at a time.

    The call limits are `config`'s (timeout_s and cpu_s per call, output_cap_bytes per stream and for
    SUBMIT's value); memory_mb and max_processes hold for the whole session."""

    def __init__(self, config: SandboxConfig) -> None:
        checked_mode()  # an unsafe mode nobody accepted is refused here, in the caller, not in the session's thread
        self.config = config
        self._lock = threading.Lock()  # one call at a time
        self._cond = threading.Condition()
        self._buffer = bytearray()
        self._ended: Execution | None = None
        self._requests_r, self._requests_w = os.pipe()
        self._stop_r, self._stop_w = os.pipe()
        session = config.model_copy(update={"timeout_s": _SESSION_S, "cpu_s": None,
                                            "max_output_mb": 1 << 20})
        stream = Stream(stdin_fd=self._requests_r, on_stdout=self._feed, stop_fd=self._stop_r)
        self._thread = threading.Thread(target=self._serve, args=(session, stream), daemon=True,
                                        name="csp-sandbox-session")
        self._thread.start()

    def _serve(self, session: SandboxConfig, stream: Stream) -> None:
        try:
            ended = run(_DRIVER, files=_FILES, config=session, stream=stream)
        except Exception as error:  # noqa: BLE001 - reported to the waiting call as a start failure
            ended = Execution(stdout="", stderr=f"sandbox session failed to start: {error}", exit_code=None,
                              killed_reason="start", wall_s=0.0, cpu_s=0.0, peak_memory_mb=0.0,
                              isolation=isolation_mode())
        finally:
            os.close(self._requests_r)
        with self._cond:
            self._ended = ended
            self._cond.notify_all()

    def _feed(self, chunk: bytes) -> None:
        with self._cond:
            self._buffer += chunk
            self._cond.notify_all()

    @property
    def ended(self) -> Execution | None:
        """How the session's program ended, once it has."""
        return self._ended

    def call(self, code: str, variables: dict[str, Any]) -> CallResult:
        """Run `code` in the session's state with `variables` set first; blocks until the call ends."""
        cfg = self.config
        marker = f"\x00csp-call-{secrets.token_hex(16)}\x00".encode()
        request = {"marker": marker.decode(), "code": code, "variables": variables, "timeout_s": cfg.timeout_s,
                   "cpu_s": cfg.cpu_seconds(), "cap": cfg.output_cap_bytes}
        with self._lock, current_pool().slot():  # a slot while the call runs; the idle session holds none
            if self._ended is not None:
                return CallResult(stdout="", stderr=self._ended.stderr, status="lost", restarted=True)
            try:
                os.write(self._requests_w, (json.dumps(request) + "\n").encode())
            except BrokenPipeError:
                pass  # the program is gone; its end is reported below
            line = self._reply(marker, time.monotonic() + cfg.timeout_s + _GRACE_S)
            if line is None:
                if self._ended is None:
                    self.close()  # the driver missed its own deadline: the session cannot be trusted further
                return CallResult(stdout="", stderr=self._ended.stderr if self._ended else "", status="lost",
                                  restarted=True)
        return CallResult.model_validate_json(line)

    def _reply(self, marker: bytes, deadline: float) -> bytes | None:
        """The reply line after `marker`, or None when the session ended or the deadline passed first."""
        with self._cond:
            while (start := self._buffer.find(marker)) < 0 or self._buffer.find(b"\n", start) < 0:
                left = deadline - time.monotonic()
                if self._ended is not None or left <= 0:
                    return None
                self._cond.wait(left)
            end = self._buffer.find(b"\n", start)
            line = bytes(self._buffer[start + len(marker):end])
            del self._buffer[:end + 1]  # anything before the marker is nobody's (the driver writes only replies)
            return line

    def close(self) -> None:
        """End the session: the driver ends its worker and exits; a driver that does not is stopped."""
        try:
            os.close(self._requests_w)
        except OSError:
            pass
        self._thread.join(5.0)
        if self._thread.is_alive():
            os.write(self._stop_w, b"x")
            self._thread.join()
        for fd in (self._stop_r, self._stop_w):
            try:
                os.close(fd)
            except OSError:
                pass
