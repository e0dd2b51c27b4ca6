"""Pictures of Path-racecars instances and plans (see `csp.motion.drawing`)."""

from csp.motion.drawing import draw, duration

__all__ = ["draw", "duration"]
