"""Pictures of Path-racecars instances and plans (see `csp.tasks.motion_drawing`)."""

from csp.tasks.motion_drawing import draw, duration

__all__ = ["draw", "duration"]
