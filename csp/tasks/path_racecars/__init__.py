"""Path-Racecars: disk cars cross a track among obstacles to goal regions on the right."""

from csp.tasks.path_racecars.task import PathRacecars

__all__ = ["PathRacecars"]
