"""Bounded capture of a stream: keep the head and the tail, count what was dropped."""

from __future__ import annotations


class BoundedBuffer:
    """Keeps at most `cap` bytes (half head, half tail) of everything fed to it."""

    def __init__(self, cap: int) -> None:
        self.cap = cap
        self.head = bytearray()
        self.tail = bytearray()
        self.total = 0

    def feed(self, chunk: bytes) -> None:
        self.total += len(chunk)
        room = self.cap // 2 - len(self.head)
        if room > 0:
            self.head += chunk[:room]
            chunk = chunk[room:]
        if chunk:
            # The tail matters: answers are printed last, so keep the final bytes too.
            self.tail += chunk
            limit = self.cap - self.cap // 2
            if len(self.tail) > 2 * limit:
                del self.tail[: len(self.tail) - limit]

    @property
    def truncated(self) -> bool:
        return self.total > self.cap

    def text(self, name: str) -> str:
        """Decoded capture, with an explicit marker where bytes were dropped."""
        if not self.truncated:
            return (bytes(self.head) + bytes(self.tail)).decode("utf-8", "replace")
        limit = self.cap - self.cap // 2
        tail = bytes(self.tail[-limit:])
        dropped = self.total - len(self.head) - len(tail)
        marker = f"\n[csp.sandbox: {dropped} bytes of {name} truncated]\n"
        return bytes(self.head).decode("utf-8", "replace") + marker + tail.decode("utf-8", "replace")
