"""Shape Formation: one arm moves colour boxes onto grid points of target outlines, within a time limit."""

from csp.tasks.shape_formation.task import ShapeFormation

__all__ = ["ShapeFormation"]
