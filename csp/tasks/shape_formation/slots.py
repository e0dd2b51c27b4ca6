"""Shape Formation's placement library for step-wise methods, from the target shapes' geometry alone.

For a shape whose colour has n boxes, the library holds n evenly spaced points along its outline
(the spacing rule's even gap: perimeter / n on a circle or polygon, both ends included on a
line) at a fixed grid of phases: on a closed outline the first point sits at arc parameter
((j + 1/2) / phases) x even gap from the outline's origin (angle 0 on a circle, the first vertex
of a polygon), j = 0 .. phases - 1, with `phases` the instance's stated number (PHASES when it
states none); a line has its one end-to-end set (the rule fixes it). A phase is offered only when
all its n points satisfy the static rules with MARGIN to spare (footprint on the table, clear of
every bowl, no two of its footprints overlapping). Nothing here looks at boxes' starts, costs or
any planner: which box goes where and in what order is the method's choice. Once a box sits on a
shape, the spacing rule keeps only that phase's points for the rest of the shape's boxes
(`phase_of` tells the task which phase a slot belongs to).
"""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel, ConfigDict

from csp.tasks.shape_formation.outline import Outline

PHASES = 5  # phases per closed outline when the instance states none (its `phases` field wins)
OFFSET = 0.5  # phase j's first point sits at (j + OFFSET) / phases of the even gap
MARGIN = 1e-4  # metres kept beyond the static rules, so places rounded to 4 decimals stay legal

XY = tuple[float, float]


class ShapeSlots(BaseModel):
    """One shape's offered points: `points[j * n + k]` is the k-th point of the j-th legal phase."""

    model_config = ConfigDict(frozen=True)

    n: int
    phases: list[int]  # the phase indices j kept (all rules met)
    points: list[XY]

    def phase_of(self, slot: int) -> int:
        """The phase (position in `phases`) of a slot index."""
        return slot // self.n if self.n else 0


def even_points(outline: Outline, n: int, phase: float) -> np.ndarray:
    """n points at the even gap along the outline, the first at arc parameter `phase` (closed) or at both ends (line)."""
    if n <= 0:
        return np.zeros((0, 2))
    if not outline.closed:
        ks = np.array([0.5]) if n == 1 else np.arange(n) / (n - 1)
        return outline.points_at(outline.length * ks)
    return outline.points_at(phase + np.arange(n) * outline.even_gap(n))


def meets_static_rules(points: np.ndarray, table: tuple[float, float, float, float], size: float,
                       bowls: list[tuple[XY, float]]) -> bool:
    """All footprints on the table and clear of bowls, and no two overlapping, each with MARGIN to spare."""
    xmin, ymin, xmax, ymax = table
    h = size / 2 + MARGIN
    x, y = points[:, 0], points[:, 1]
    if not ((x >= xmin + h) & (x <= xmax - h) & (y >= ymin + h) & (y <= ymax - h)).all():
        return False
    for (cx, cy), r in bowls:
        dx = np.maximum(np.abs(cx - x) - size / 2, 0.0)
        dy = np.maximum(np.abs(cy - y) - size / 2, 0.0)
        if (np.hypot(dx, dy) <= r + MARGIN).any():
            return False
    d = np.abs(points[:, None, :] - points[None, :, :])
    hit = (d < size + MARGIN).all(-1)
    np.fill_diagonal(hit, False)
    return not hit.any()


def shape_slots(outline: Outline, n: int, table: tuple[float, float, float, float], size: float,
                bowls: list[tuple[XY, float]], phases: int = PHASES) -> ShapeSlots:
    """The library for one shape (see the module docstring)."""
    kept: list[int] = []
    points: list[XY] = []
    for j in range(phases) if outline.closed else range(1):
        pts = even_points(outline, n, outline.even_gap(n) * (j + OFFSET) / phases)
        rounded = np.round(pts, 4)
        if n and meets_static_rules(rounded, table, size, bowls):
            kept.append(j)
            points += [(float(p[0]), float(p[1])) for p in rounded]
    return ShapeSlots(n=n, phases=kept, points=points)



def library(instance, outlines: list[Outline]) -> list[ShapeSlots]:
    """The library of every shape of a Shape Formation instance, `outlines` in the instance's shape order."""
    bowls = [(b.center, b.radius) for b in instance.bowls.values()]
    phases = int(getattr(instance, "phases", PHASES))
    return [shape_slots(outline, sum(b.color == shape.color for b in instance.boxes.values()), instance.table,
                        instance.box_size, bowls, phases) for shape, outline in zip(instance.shapes, outlines, strict=True)]
