"""A scripted server speaking Anthropic's Messages API on loopback, for tests.

POST /v1/messages with the system prompt as a top-level field and content blocks; replies carry
Anthropic's usage figures (input, output, cache-read and cache-write tokens) and its error bodies
(`{"type": "error", "error": {"type": "overloaded_error", ...}}`, status 529 when overloaded).
"""

from __future__ import annotations

from typing import Any

from csp.testing.fake_openai import LOOPBACK, FakeOpenAIServer, Reply

# OpenAI's finish reasons as Anthropic's stop reasons.
STOP_REASONS = {"stop": "end_turn", "length": "max_tokens"}


class FakeAnthropicServer(FakeOpenAIServer):
    """The loopback server with Anthropic's reply and error shapes."""

    @property
    def base_url(self) -> str:
        return f"http://{LOOPBACK}:{self._server.server_port}"

    def ok_payload(self, body: dict[str, Any], reply: Reply) -> dict[str, Any]:
        """A Messages API reply; `input_tokens` excludes cached tokens, as Anthropic counts them."""
        return {"id": f"msg_{len(self.requests):04d}", "type": "message", "role": "assistant",
                "model": self.served_model or body.get("model", "fake"),
                "content": [{"type": "text", "text": reply.content}], "stop_reason": STOP_REASONS.get(reply.finish_reason, reply.finish_reason),
                "stop_sequence": None,
                "usage": {"input_tokens": reply.prompt_tokens, "output_tokens": reply.completion_tokens,
                          "cache_creation_input_tokens": reply.cache_write_tokens,
                          "cache_read_input_tokens": reply.cache_read_tokens}}

    def error_payload(self, reply: Reply) -> dict[str, Any]:
        return {"type": "error", "error": {"type": reply.error_type, "message": reply.content or f"status {reply.status}"}}


def overloaded(retry_after: str = "0") -> Reply:
    """Anthropic's 529: the API is temporarily overloaded."""
    return Reply(status=529, error_type="overloaded_error", content="Overloaded", headers={"retry-after": retry_after})


def rate_limited(retry_after: str = "0") -> Reply:
    """Anthropic's 429 with its `retry-after` header."""
    return Reply(status=429, error_type="rate_limit_error", content="Number of request tokens has exceeded your "
                 "per-minute rate limit", headers={"retry-after": retry_after})


def invalid_request(message: str) -> Reply:
    """Anthropic's 400: the request itself is wrong, so retrying cannot help."""
    return Reply(status=400, error_type="invalid_request_error", content=message)
