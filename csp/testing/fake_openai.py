"""A scripted OpenAI-compatible chat-completions server on loopback, for tests and benchmarks.

It speaks the real protocol (POST /v1/chat/completions, JSON in and out, usage figures, error
statuses with `Retry-After`), so the provider path (dspy.LM through LiteLLM over HTTP) is
exercised exactly as against a hosted provider or a local vLLM/Ollama/llama.cpp server.
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

LOOPBACK = "127.0.0.1"  # the fake servers listen here only


@dataclass
class Reply:
    """One scripted response: a status, a body (chat content or an error), an optional delay."""

    content: str = ""
    status: int = 200
    delay_s: float = 0.0
    headers: dict[str, str] = field(default_factory=dict)
    prompt_tokens: int = 100
    completion_tokens: int = 50
    cache_read_tokens: int = 0
    cache_write_tokens: int = 0
    error_type: str = "server_error"
    # Why the model stopped: stop, or length for a reply cut at max_tokens (Anthropic: end_turn / max_tokens).
    finish_reason: str = "stop"


Responder = Callable[[dict[str, Any]], Reply]


class FakeOpenAIServer:
    """Serves scripted replies: a fixed queue first, then a responder function for the rest."""

    def __init__(self, responder: Responder | None = None, queue: list[Reply] | None = None, *,
                 served_model: str | None = None, port: int = 0):
        self.responder = responder
        self.served_model = served_model  # the model version the server reports; else the one asked for
        self.queue = list(queue or [])
        self.requests: list[dict[str, Any]] = []
        self.headers_seen: list[dict[str, str]] = []
        self.paths: list[str] = []
        self.in_flight = 0
        self.max_in_flight = 0
        self.down = False
        self._lock = threading.Lock()
        # A fixed port lets a test bring a server back where a stopped one was (an outage, then recovery).
        self._server = ThreadingHTTPServer((LOOPBACK, port), self._handler())
        self._server.daemon_threads = True
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)

    @property
    def base_url(self) -> str:
        return f"http://{LOOPBACK}:{self._server.server_port}/v1"

    @property
    def port(self) -> int:
        return int(self._server.server_port)

    def __enter__(self) -> FakeOpenAIServer:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def stop(self) -> None:
        """Go down: refuse new connections and drop kept-alive ones without a reply (an outage)."""
        self.down = True
        self._server.shutdown()
        self._server.server_close()

    def next_reply(self, body: dict[str, Any]) -> Reply:
        with self._lock:
            self.requests.append(body)
            if self.queue:
                return self.queue.pop(0)
        if self.responder is None:
            return Reply(status=500, content="no scripted reply left")
        return self.responder(body)

    def ok_payload(self, body: dict[str, Any], reply: Reply) -> dict[str, Any]:
        """A chat completion in OpenAI's shape (prompt tokens include the cached ones, as OpenAI counts)."""
        usage: dict[str, Any] = {"prompt_tokens": reply.prompt_tokens, "completion_tokens": reply.completion_tokens,
                                 "total_tokens": reply.prompt_tokens + reply.completion_tokens}
        if reply.cache_read_tokens:
            usage["prompt_tokens_details"] = {"cached_tokens": reply.cache_read_tokens}
        return {"id": f"chatcmpl-{len(self.requests)}", "object": "chat.completion", "created": int(time.time()),
                "model": self.served_model or body.get("model", "fake"),
                "choices": [{"index": 0, "finish_reason": reply.finish_reason,
                             "message": {"role": "assistant", "content": reply.content}}],
                "usage": usage}

    def error_payload(self, reply: Reply) -> dict[str, Any]:
        """An error body in OpenAI's shape."""
        return {"error": {"message": reply.content or f"status {reply.status}", "type": reply.error_type,
                          "code": reply.status}}

    def _handler(self) -> type[BaseHTTPRequestHandler]:
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"
            # Headers and body go out as separate writes; with Nagle's algorithm and the client's
            # delayed ACK that adds ~40 ms to every reply, which a latency benchmark must not see.
            disable_nagle_algorithm = True

            def log_message(self, format: str, *args: Any) -> None:  # keep test output clean
                pass

            def do_POST(self) -> None:  # noqa: N802 (the http.server API)
                if server.down:  # a kept-alive connection to a stopped server: dropped, no reply
                    self.close_connection = True
                    return
                length = int(self.headers.get("Content-Length") or 0)
                body = json.loads(self.rfile.read(length) or b"{}")
                with server._lock:
                    server.headers_seen.append(dict(self.headers))
                    server.paths.append(self.path)
                    server.in_flight += 1
                    server.max_in_flight = max(server.max_in_flight, server.in_flight)
                try:
                    reply = server.next_reply(body)
                    if reply.delay_s:
                        time.sleep(reply.delay_s)
                    payload = server.ok_payload(body, reply) if reply.status == 200 else server.error_payload(reply)
                    data = json.dumps(payload).encode()
                    self.send_response(reply.status)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(data)))
                    for key, value in reply.headers.items():
                        self.send_header(key, value)
                    self.end_headers()
                    try:
                        self.wfile.write(data)
                    except (BrokenPipeError, ConnectionResetError):
                        pass  # the client gave up (a timeout test)
                finally:
                    with server._lock:
                        server.in_flight -= 1

        return Handler


class FakeMistralServer(FakeOpenAIServer):
    """Mistral's chat API: OpenAI's request and reply shapes, but its own flat error body."""

    def error_payload(self, reply: Reply) -> dict[str, Any]:
        return {"object": "error", "message": reply.content or f"status {reply.status}", "type": reply.error_type,
                "param": None, "code": None}


def oracle_responder(task_name: str, instances: list[Any] | None = None, **reply: Any) -> Responder:
    """A responder that answers like the oracle, so a real HTTP run can be solved end to end."""
    from dspy.lm15 import Message, Request

    from csp.oracle.engine import OracleEngine
    from csp.tasks.base import get_task
    from csp.tasks.store import load_instances

    task = get_task(task_name)
    engine = OracleEngine(task, instances if instances is not None else load_instances(task_name))

    def respond(body: dict[str, Any]) -> Reply:
        messages = body.get("messages", [])
        # OpenAI-style protocols put the system prompt in a message; Anthropic's in a top-level field.
        system = "\n".join([_text({"content": body["system"]})] if body.get("system") else []
                           + [_text(m) for m in messages if m.get("role") == "system"])
        turns = [Message.user(_text(m)) if m.get("role") == "user" else Message.assistant(_text(m))
                 for m in messages if m.get("role") in {"user", "assistant"}]
        response = engine.complete(Request(model="oracle", system=system, messages=tuple(turns)))
        return Reply(content=response.message.text or "", **reply)

    return respond


def _text(message: dict[str, Any]) -> str:
    content = message.get("content")
    if isinstance(content, list):
        return "".join(part.get("text", "") for part in content if isinstance(part, dict))
    return content or ""
