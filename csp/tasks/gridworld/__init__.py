"""Gridworld: one robot on a grid of cells `C{r},{c}` must visit every goal cell, avoiding obstacles."""

from csp.tasks.gridworld.task import Gridworld

__all__ = ["Gridworld"]
