"""Where the command lines' UsageError was first defined; it lives in csp.errors (import it from there)."""

from csp.errors import UsageError

__all__ = ["UsageError"]
