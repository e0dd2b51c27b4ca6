"""Pictures of Path-racecars instances and plans (see `csp.viz._motion`)."""

from csp.viz._motion import draw, duration

__all__ = ["draw", "duration"]
