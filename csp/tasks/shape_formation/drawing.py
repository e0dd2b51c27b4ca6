"""Pictures of Shape Formation: table, bowls, target outlines, boxes at start and placed, the arm over time."""

from __future__ import annotations

from matplotlib.patches import Circle, Polygon, Rectangle

from csp.tasks.base import Verdict
from csp.tasks.shape_formation.models import (
    CircleShape,
    LineShape,
    Move,
    PolygonShape,
    ShapeFormationInstance,
    ShapeFormationPlan,
)
from csp.tasks.shape_formation.rules import examine, timeline

_COLOUR = {"red": "#d62728", "blue": "#1f77b4", "green": "#2ca02c", "yellow": "#e6b800"}


def duration(instance: ShapeFormationInstance, plan: ShapeFormationPlan | None) -> float:
    """Seconds from the first move's start to the last place's end."""
    legs = timeline(instance, plan.moves) if plan is not None else []
    return legs[-1].t1 if legs else 0.0


def _lerp(p0: tuple[float, float], p1: tuple[float, float], f: float) -> tuple[float, float]:
    return (p0[0] + (p1[0] - p0[0]) * f, p0[1] + (p1[1] - p0[1]) * f)


def _positions_at(instance: ShapeFormationInstance, moves: list[Move], t: float | None):
    """Box positions and the gripper position at time t (None: after the whole plan)."""
    where = {n: b.position for n, b in instance.boxes.items()}
    gripper = instance.arm.home
    legs = timeline(instance, moves)
    for k in range(0, len(legs), 4):
        empty, _pick, loaded, place = legs[k:k + 4]
        box = loaded.box
        assert box is not None  # the loaded leg of a move always carries that move's box
        if t is None or t >= place.t0:
            where[box], gripper = place.p1, place.p1
            continue
        if t >= loaded.t0:
            f = (t - loaded.t0) / (loaded.t1 - loaded.t0) if loaded.t1 > loaded.t0 else 1.0
            where[box] = gripper = _lerp(loaded.p0, loaded.p1, f)
        elif t >= empty.t0:
            f = (t - empty.t0) / (empty.t1 - empty.t0) if empty.t1 > empty.t0 else 1.0
            gripper = _lerp(empty.p0, empty.p1, min(f, 1.0))
        break
    return where, gripper


def _square(ax, p, size, colour, **kw):
    ax.add_patch(Rectangle((p[0] - size / 2, p[1] - size / 2), size, size, facecolor=colour, **kw))


def draw(ax, instance: ShapeFormationInstance, plan: ShapeFormationPlan | None, verdict: Verdict | None,
         t: float | None) -> None:
    """Draw the instance, and with a plan its placements (or the state at time t); the first
    violation's boxes are outlined in red."""
    inst = instance
    x0, y0, x1, y1 = inst.table
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor="#f3e9d2", edgecolor="#8b6d3f", lw=1.5))
    for name, bowl in inst.bowls.items():
        ax.add_patch(Circle(bowl.center, bowl.radius, facecolor="#9e9e9e", edgecolor="#555555", alpha=0.8))
        ax.annotate(name, bowl.center, ha="center", va="center", fontsize=6, color="white")
    for shape in inst.shapes:
        colour = _COLOUR.get(shape.color, shape.color)
        style = {"fill": False, "edgecolor": colour, "lw": 1.2, "ls": "--"}
        if isinstance(shape, CircleShape):
            ax.add_patch(Circle(shape.center, shape.radius, **style))
        elif isinstance(shape, PolygonShape):
            ax.add_patch(Polygon(shape.vertices, closed=True, **style))
        elif isinstance(shape, LineShape):
            ax.plot([shape.start[0], shape.end[0]], [shape.start[1], shape.end[1]], ls="--", color=colour, lw=1.2)
    ax.plot(*inst.arm.home, marker="x", color="black", ms=8)
    s = inst.box_size
    moves = plan.moves if plan is not None else []
    moved = {m.box for m in moves if m.box in inst.boxes}
    where, gripper = _positions_at(inst, moves, t)
    bad = set()
    if plan is not None and verdict is not None and not verdict.valid:
        bad = set(examine(inst, plan).boxes)
    for name, box in inst.boxes.items():
        colour = _COLOUR.get(box.color, box.color)
        if name in moved:
            _square(ax, box.position, s, colour, alpha=0.25, edgecolor=colour, ls=":", lw=0.8)
            ax.annotate("", where[name], box.position,
                        arrowprops={"arrowstyle": "->", "color": colour, "alpha": 0.4, "lw": 0.7})
        edge = "red" if name in bad else "black"
        _square(ax, where[name], s, colour, alpha=0.95, edgecolor=edge, lw=2.0 if name in bad else 0.6)
    if plan is not None:
        ax.plot(*gripper, marker="o", color="black", ms=5, mfc="none")
    title = f"shape_formation {inst.id} (tier {inst.tier})"
    if verdict is not None:
        title += f": {verdict.code}" + (f" - {verdict.message}" if not verdict.valid else
                                       f", {verdict.metrics.get('cost', 0):.2f} s of {inst.t_max:g} s")
    if t is not None:
        title += f"  t = {t:.2f} s"
    ax.set_title(title, fontsize=8, wrap=True)
    ax.set_xlim(x0 - 0.03, x1 + 0.03)
    ax.set_ylim(min(y0, inst.arm.home[1]) - 0.03, y1 + 0.03)
    ax.set_aspect("equal")
