"""BoxLift: lift every box within a step budget, lifters combining on heavy boxes."""

from csp.tasks.boxlift.task import BoxLift

__all__ = ["BoxLift"]
