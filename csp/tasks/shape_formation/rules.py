"""Shape Formation's rules: the geometry of an instance (outlines, grid points, the planner's scene), the
canonical reading of a place, the arm's timeline and the validator (`examine`), which applies the rules
in the order `csp.tasks.shape_formation.task` documents."""

from __future__ import annotations

import math
from dataclasses import dataclass

from csp.tasks.base import Verdict
from csp.tasks.shape_formation import plan as shape_plan
from csp.tasks.shape_formation.models import (
    XY,
    CircleShape,
    LineShape,
    Move,
    PolygonShape,
    ShapeFormationInstance,
    ShapeFormationPlan,
)
from csp.tasks.shape_formation.outline import Outline


def outline_of(shape: CircleShape | PolygonShape | LineShape) -> Outline:
    """The outline a shape's boxes go on: its circle, its closed polygon or its segment."""
    if isinstance(shape, CircleShape):
        return Outline.circle(shape.center, shape.radius)
    if isinstance(shape, PolygonShape):
        return Outline.polygon(list(shape.vertices))
    return Outline.line(shape.start, shape.end)


def scene_of(inst: ShapeFormationInstance) -> shape_plan.Scene:
    """The instance as the planners (`csp.tasks.shape_formation.plan`, `.exact`) read it."""
    return shape_plan.Scene(
        table=inst.table, size=inst.box_size,
        boxes={n: (b.color, b.position) for n, b in inst.boxes.items()},
        bowls=[(b.center, b.radius) for b in inst.bowls.values()],
        outlines=[(s.color, outline_of(s)) for s in inst.shapes],
        home=inst.arm.home, v_max=inst.arm.v_max, handle=inst.arm.handle_time,
    )


def fmt_point(p: XY) -> str:
    """A point as the prompt and the verdicts write it: [x, y] to the millimetre."""
    return f"[{p[0]:.3f}, {p[1]:.3f}]"


@dataclass(frozen=True)
class Leg:
    """One interval of the arm's timeline: the gripper goes from p0 to p1 (equal while handling)."""

    t0: float
    t1: float
    p0: XY
    p1: XY
    box: str | None  # the box in the gripper (or being picked / placed)
    move: int


def timeline(inst: ShapeFormationInstance, moves: list[Move]) -> list[Leg]:
    """The arm's legs for known boxes, in order: empty travel, pick, loaded travel, place."""
    legs: list[Leg] = []
    t, pos = 0.0, inst.arm.home
    v, h = inst.arm.v_max, inst.arm.handle_time
    where = {n: b.position for n, b in inst.boxes.items()}
    for k, m in enumerate(moves):
        if m.box not in where:
            break
        start = where[m.box]
        for p0, p1, dur, box in ((pos, start, math.dist(pos, start) / v, None), (start, start, h, m.box),
                                 (start, m.place, math.dist(start, m.place) / v, m.box),
                                 (m.place, m.place, h, m.box)):
            legs.append(Leg(t, t + dur, p0, p1, box, k))
            t += dur
        where[m.box] = m.place
        pos = m.place
    return legs


@dataclass
class Finding:
    """A validation result with the boxes to highlight in pictures."""

    verdict: Verdict
    boxes: list[str]


def grids_of(inst: ShapeFormationInstance) -> list[list[list[XY]]]:
    """Per shape (instance order), per phase, its points: the only places the rules allow."""
    scene_points = []
    for sh in inst.shapes:
        n = sum(b.color == sh.color for b in inst.boxes.values())
        grid = shape_plan.grid_points(outline_of(sh), n, inst.phases)
        scene_points.append([[(float(x), float(y)) for x, y in phase] for phase in grid])
    return scene_points


def read_place(inst: ShapeFormationInstance, grid: list[list[XY]], p: XY) -> tuple[int, int] | None:
    """The canonical reading of a place: the (phase, index) of the nearest grid point of the shape,
    when it lies within the tolerance; None otherwise."""
    best = min(((math.dist(p, q), j, k) for j, phase in enumerate(grid) for k, q in enumerate(phase)), default=None)
    if best is None or best[0] > inst.on_shape_tolerance + 1e-9:
        return None
    return best[1], best[2]


def examine(inst: ShapeFormationInstance, plan: ShapeFormationPlan) -> Finding:
    """Read every place as its grid point, then apply every rule in the documented order; the first
    violation wins."""
    scene = scene_of(inst)
    grids = grids_of(inst)
    shape_of = {s.color: i for i, s in enumerate(inst.shapes)}
    where = {n: b.position for n, b in inst.boxes.items()}
    phase_of: dict[int, tuple[int, str]] = {}  # shape index -> (phase, the box that fixed it)
    placed_at: dict[str, int] = {}
    t, pos = 0.0, inst.arm.home
    v, h = inst.arm.v_max, inst.arm.handle_time
    for k, m in enumerate(plan.moves):
        name = m.box
        if name not in where:
            return Finding(Verdict.fail("unknown_box", f"move {k} names box {name!r}, which is not in the instance",
                                        step=k), [])
        if name in placed_at:
            return Finding(Verdict.fail("box_moved_twice", f"move {k} picks {name} again (already placed by move "
                                        f"{placed_at[name]}); each box is moved at most once", step=k), [name])
        i = shape_of[inst.boxes[name].color]
        at = read_place(inst, grids[i], m.place)
        if at is None:
            return Finding(Verdict.fail("off_grid", f"move {k}: {name} placed at {fmt_point(m.place)} is not within "
                                        f"{inst.on_shape_tolerance:g} m of any grid point of the {inst.shapes[i].color} "
                                        f"{inst.shapes[i].type}", step=k), [name])
        if i in phase_of and phase_of[i][0] != at[0]:
            first = phase_of[i][1]
            return Finding(Verdict.fail("uneven_spacing", f"move {k}: {name} goes to phase {at[0]} of the "
                                        f"{inst.shapes[i].color} {inst.shapes[i].type}, but {first} is on phase "
                                        f"{phase_of[i][0]}; all boxes of a shape share one phase", step=k),
                           [name, first])
        place = grids[i][at[0]][at[1]]
        if not shape_plan.on_table(scene, place):
            return Finding(Verdict.fail("off_table", f"move {k}: {name} placed at {fmt_point(place)} is not entirely on "
                                        f"the table {list(inst.table)}", step=k), [name])
        bowl = shape_plan.touches_bowl(scene, place)
        if bowl is not None:
            bname = list(inst.bowls)[bowl]
            return Finding(Verdict.fail("on_bowl", f"move {k}: {name} placed at {fmt_point(place)} touches {bname}",
                                        step=k), [name])
        for other, q in where.items():
            if other != name and shape_plan.overlaps(place, q, inst.box_size):
                return Finding(Verdict.fail("overlap", f"move {k}: {name} placed at {fmt_point(place)} overlaps {other} "
                                            f"at {fmt_point(q)}", step=k), [name, other])
        start = where[name]
        t += (math.dist(pos, start) + math.dist(start, place)) / v + 2 * h
        if t > inst.t_max + 1e-9:
            return Finding(Verdict.fail("over_time", f"move {k} ({name}) ends at {t:.2f} s, after the time limit "
                                        f"{inst.t_max:g} s", step=k, time=t), [name])
        where[name] = place
        placed_at[name] = k
        phase_of.setdefault(i, (at[0], name))
        pos = place
    for name, b in inst.boxes.items():
        if name in placed_at:
            continue
        i = shape_of[b.color]
        at = read_place(inst, grids[i], b.position)
        if at is None or (i in phase_of and phase_of[i][0] != at[0]):
            return Finding(Verdict.fail("off_shape", f"{name} at {fmt_point(b.position)} is never moved and is not on a "
                                        f"point of the {inst.shapes[i].color} {inst.shapes[i].type}'s phase"), [name])
    return Finding(Verdict.ok(cost=round(t, 6), moves=float(len(plan.moves))), [])

