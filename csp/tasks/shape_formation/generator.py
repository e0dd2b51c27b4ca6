"""Shape Formation's generator: shapes drawn to size and kept apart, bowls that leave every shape a legal
phase, box starts off their own grid points; a draw the reference cannot solve (or whose time limit it
misses) is rejected, and from tier 3 on the time limit is set from the reference's time."""

from __future__ import annotations

import math
import random

from shapely.geometry.base import BaseGeometry

from csp.tasks.base import RejectedInstance, TaskSpec
from csp.tasks.shape_formation import plan as shape_plan
from csp.tasks.shape_formation.models import (
    XY,
    CircleShape,
    LineShape,
    PolygonShape,
    ShapeArm,
    ShapeBowl,
    ShapeBox,
    ShapeFormationInstance,
    ShapeFormationLimits,
    ShapeFormationPlan,
    ShapeFormationTier,
)
from csp.tasks.shape_formation.rules import examine, grids_of, outline_of
from csp.tasks.shape_formation.solver import solve_reference

COLOURS = ["red", "blue", "green", "yellow"]
_TRIES = 200  # placement draws per item before a whole draw is rejected


def implied_spacing_band(shapes: list[CircleShape | PolygonShape | LineShape], boxes: list[int],
                         tolerance: float) -> tuple[float, float]:
    """The task card's spacing band that the grid rule implies: places read as evenly spaced points may
    each lie `tolerance` off them, so a gap along the outline can differ from the even gap by twice
    that, times up to 2.5 where projecting onto a polygon near a corner (60 degrees or wider) moves the
    arc position further than the place moved; the band allows it on the shortest even gap."""
    gaps = []
    for shape, n in zip(shapes, boxes, strict=True):
        outline = outline_of(shape)
        if n >= 2:
            gaps.append(outline.even_gap(n) if outline.closed else outline.length / (n - 1))
    if not gaps:
        return (1.0, 1.0)
    slack = 5 * tolerance / min(gaps)
    return (math.floor((1 - slack) * 1000) / 1000, math.ceil((1 + slack) * 1000) / 1000)


def _r(x: float) -> float:
    return round(x, 3)


def _draw_shape(rng: random.Random, kind: str, color: str, n: int, lim: ShapeFormationLimits) -> CircleShape | PolygonShape | LineShape:
    """A shape sized so that n evenly spread boxes sit one drawn gap apart, centred at the origin."""
    gap = rng.uniform(*lim.gap)
    turn = rng.uniform(0, 2 * math.pi)
    if kind == "circle":
        return CircleShape(color=color, center=(0.0, 0.0), radius=_r(n * gap / (2 * math.pi)))
    if kind == "line":
        half = (n - 1) * gap / 2
        dx, dy = half * math.cos(turn), half * math.sin(turn)
        return LineShape(color=color, start=(_r(-dx), _r(-dy)), end=(_r(dx), _r(dy)))
    sides = 3 if kind == "triangle" else 4
    side = n * gap / sides
    circum = side / (2 * math.sin(math.pi / sides))
    verts = [(_r(circum * math.cos(turn + 2 * math.pi * k / sides)), _r(circum * math.sin(turn + 2 * math.pi * k / sides)))
             for k in range(sides)]
    return PolygonShape(color=color, vertices=verts)


def _shifted(shape: CircleShape | PolygonShape | LineShape, dx: float, dy: float) -> CircleShape | PolygonShape | LineShape:
    if isinstance(shape, CircleShape):
        return shape.model_copy(update={"center": (_r(shape.center[0] + dx), _r(shape.center[1] + dy))})
    if isinstance(shape, PolygonShape):
        return shape.model_copy(update={"vertices": [(_r(x + dx), _r(y + dy)) for x, y in shape.vertices]})
    return shape.model_copy(update={"start": (_r(shape.start[0] + dx), _r(shape.start[1] + dy)),
                                    "end": (_r(shape.end[0] + dx), _r(shape.end[1] + dy))})


def _uniform_point(rng: random.Random, table: tuple[float, float, float, float], inset: float) -> XY:
    return (_r(rng.uniform(table[0] + inset, table[2] - inset)), _r(rng.uniform(table[1] + inset, table[3] - inset)))



def generate_instance(spec: TaskSpec, tier: int, seed: int, instance_id: str) -> ShapeFormationInstance:
    """Draw shapes (kept apart), bowls and box starts; reject draws the reference cannot solve in time."""
    lim = spec.limits_as(ShapeFormationLimits)
    params = spec.tier_params(tier, ShapeFormationTier)
    rng = random.Random(seed)
    table, s = lim.table, lim.box_size
    shapes = _draw_shapes(rng, params, lim)
    bowls = _draw_bowls(rng, params, lim, shapes)
    boxes = _draw_boxes(rng, params, lim, shapes, bowls)
    inst = ShapeFormationInstance(
        task="shape_formation", id=instance_id, tier=tier, seed=seed, table=table, box_size=s, boxes=boxes,
        bowls=bowls, shapes=shapes, arm=ShapeArm(home=lim.home, v_max=lim.v_max, handle_time=lim.handle_time),
        t_max=params.t_max or math.inf, phases=lim.phases, on_shape_tolerance=lim.on_shape_tolerance,
        spacing_band=implied_spacing_band(shapes, params.boxes, lim.on_shape_tolerance))
    if _points_of_two_shapes_overlap(inst):
        raise RejectedInstance("grid points of two shapes overlap")
    found = solve_reference(inst)
    if found is None:
        raise RejectedInstance("the reference finds no legal phase or order")
    if params.t_factor is not None:
        # T binds: a fixed factor of the reference's time, rounded up to a tenth of a second.
        inst.t_max = math.ceil(found.cost * params.t_factor * 10 - 1e-9) / 10
    verdict = examine(inst, ShapeFormationPlan(moves=found.moves)).verdict
    if not verdict.valid:
        raise RejectedInstance(f"the reference plan fails: {verdict.code}")
    return inst


def _draw_shapes(rng: random.Random, params: ShapeFormationTier,
                 lim: ShapeFormationLimits) -> list[CircleShape | PolygonShape | LineShape]:
    """The tier's shapes in order, each placed uniformly where it stays on the table, apart from the others."""
    table, s = lim.table, lim.box_size
    shapes: list[CircleShape | PolygonShape | LineShape] = []
    regions: list[BaseGeometry] = []
    for k, (kind, n) in enumerate(zip(params.shapes, params.boxes, strict=True)):
        base = _draw_shape(rng, kind, COLOURS[k], n, lim)
        region0 = outline_of(base).region()
        minx, miny, maxx, maxy = region0.bounds
        pad = s  # keeps every slot's footprint on the table
        if maxx - minx + 2 * pad > table[2] - table[0] or maxy - miny + 2 * pad > table[3] - table[1]:
            raise RejectedInstance("shape larger than the table")
        for _try in range(_TRIES):
            dx = rng.uniform(table[0] + pad - minx, table[2] - pad - maxx)
            dy = rng.uniform(table[1] + pad - miny, table[3] - pad - maxy)
            shape = _shifted(base, dx, dy)
            region = outline_of(shape).region()
            if all(region.distance(other) >= lim.shape_clearance for other in regions):
                break
        else:
            raise RejectedInstance("no room for a shape")
        shapes.append(shape)
        regions.append(region)
    return shapes


def _draw_bowls(rng: random.Random, params: ShapeFormationTier, lim: ShapeFormationLimits,
                shapes: list[CircleShape | PolygonShape | LineShape]) -> dict[str, ShapeBowl]:
    """The tier's bowls, apart from one another, each leaving every shape some legal phase."""
    table, s = lim.table, lim.box_size
    bowls: dict[str, ShapeBowl] = {}
    for k in range(params.bowls):
        radius = _r(rng.uniform(*lim.bowl_radius))
        for _try in range(_TRIES):
            center = _uniform_point(rng, table, radius)
            if any(math.dist(center, b.center) < radius + b.radius + s for b in bowls.values()):
                continue
            # A bowl may cut into an outline, but every shape must keep some legal rotation of its slots.
            trial = shape_plan.Scene(table=table, size=s, boxes={}, home=lim.home, v_max=lim.v_max,
                                     handle=lim.handle_time, outlines=[],
                                     bowls=[(b.center, b.radius) for b in bowls.values()] + [(center, radius)])
            if all(shape_plan.phase_grids(trial, outline_of(sh), n, lim.phases)
                   for sh, n in zip(shapes, params.boxes, strict=True)):
                break
        else:
            raise RejectedInstance("no room for a bowl")
        bowls[f"bowl_{k + 1}"] = ShapeBowl(center=center, radius=radius)
    return bowls


def _draw_boxes(rng: random.Random, params: ShapeFormationTier, lim: ShapeFormationLimits,
                shapes: list[CircleShape | PolygonShape | LineShape], bowls: dict[str, ShapeBowl]) -> dict[str, ShapeBox]:
    """Each shape's boxes, started on the table clear of the bowls and of one another, off their own grid."""
    table, s = lim.table, lim.box_size
    boxes: dict[str, ShapeBox] = {}
    for shape, n in zip(shapes, params.boxes, strict=True):
        # A start is never read as a point of its own shape, so every box has to be moved.
        own = shape_plan.grid_points(outline_of(shape), n, lim.phases).reshape(-1, 2)
        for j in range(n):
            for _try in range(_TRIES):
                p = _uniform_point(rng, table, s / 2)
                clear = all(shape_plan.square_disk_distance(p, s, b.center) > b.radius + 0.005 for b in bowls.values())
                apart = all(not shape_plan.overlaps(p, q.position, s, 0.005) for q in boxes.values())
                off = min(math.dist(p, q) for q in own) > 2 * lim.on_shape_tolerance
                if clear and apart and off:
                    break
            else:
                raise RejectedInstance("no room for a box")
            boxes[f"{shape.color}_{j + 1}"] = ShapeBox(color=shape.color, position=p)
    return boxes


def _points_of_two_shapes_overlap(inst: ShapeFormationInstance) -> bool:
    grids = [[q for phase in g for q in phase] for g in grids_of(inst)]
    return any(shape_plan.overlaps(p, q, inst.box_size)
               for i in range(len(grids)) for j in range(i + 1, len(grids)) for p in grids[i] for q in grids[j])
