"""Shape Formation: one arm moves colour boxes onto grid points of target outlines, within a time limit.

A table holds colour boxes (axis-aligned square footprints of side `box_size`), bowls (disks)
and one target shape per colour: a circle, a polygon or a line. The arm's gripper starts at
`arm.home`, travels in straight lines at `arm.v_max` and spends `arm.handle_time` on each pick
and on each place. Answer: a JSON list of moves `{"box": "red_1", "place": [x, y]}` done in
order; each move travels from the gripper's position to the box, picks it, carries it to
`place` and puts it down there. The arm does not return home. Cost: the plan's total time.

Grid points. A shape whose colour has n boxes has a grid of points spread one even gap apart along
its outline: on a line the n points from end to end (gap length / (n - 1); one box: the middle);
on a circle or polygon (gap perimeter / n) `phases` phases, phase j's points at arc lengths
(j + 1/2) / phases x gap + i x gap from the outline's origin (a circle's point at angle 0 running
counter-clockwise, a polygon's first vertex running through the vertices in order). Every box
ends on a point of its shape, all boxes of a shape on one phase and each on its own point, so the
boxes are spread exactly evenly.

Canonical reading: a place within `on_shape_tolerance` of a grid point of its box's shape (the
nearest, if several) is read as that point before any rule runs; every rule and the time are
judged at the point, so how the coordinates are written (digits, exponent, an error inside the
tolerance) never changes legality or cost. A place farther from every grid point is `off_grid`.
Box names are read exactly as the instance spells them (any other spelling is `unknown_box`).

Rules, checked move by move in order, then on the final layout (first violation wins; `step` is
the 0-based index of the move, None for a box never moved). Each placement is judged against the
table at that moment: boxes already placed sit at their points, boxes not yet moved at their starts.
- `unknown_box`: a move names a box not in the instance.
- `box_moved_twice`: a move picks a box that an earlier move already placed.
- `off_grid`: the place is not within the tolerance of any grid point of the box's shape.
- `uneven_spacing`: the point is on another phase than an earlier box's on the same shape.
- `off_table`: the point's footprint is not entirely on the table.
- `on_bowl`: the point's footprint touches a bowl (its distance to the bowl's centre <= radius).
- `overlap`: the point's footprint interior meets another box's footprint (edges may touch);
  also two boxes on one point.
- `over_time`: the move ends after `t_max`.
- `off_shape`: after the last move, a box never moved is not on a grid point of its shape's phase
  (starts are drawn off every grid point, so every box has to be moved).
Parse failures: `malformed` (no JSON list of moves), `wrong_type` (a move that is not an object
with a string `box` and a `place` of two finite numbers), `duplicate_key` (an object repeating a key).

Scorings: nothing was published for this task, so `paper` applies exactly the `strict` rules.

Time limit: tiers with `t_max` use it; tiers with `t_factor` (tier 3 on) set t_max to the
reference's time times the factor, rounded up to 0.1 s, so T fits the reference with a margin
and a plan 25% slower than the reference misses it.

Reference solver (`csp.tasks.shape_formation.exact`): A* over (boxes moved, points filled, gripper's
point), each shape's phase fixed by its first box, a point covering a waiting box's start filled
only after that box has left; the heuristic is the sum of two optimal assignments (each waiting
box carried to its own free point; each reached from its own source: the gripper's point or a
point still to be filled), which is admissible. It starts from the fast planner's plan
(`csp.tasks.shape_formation.plan`: per shape the legal phase of least Hungarian assignment cost, then a
nearest-ready tour improved by 2-opt and relocations) and runs to the end on up to 10 boxes
(tiers 1-3: optimal, `proven`); on larger instances it stops after a fixed number of expansions
and keeps the better plan, with the least f-value left open as the bound (never below the
closed-form bound: each box moved once at least its distance to its outline, home to the nearest
box, the least start-to-outline distance per later empty leg). Deterministic: the same on every
machine.
"""

from __future__ import annotations

import json
import math
import random
import time
from dataclasses import dataclass
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, model_validator
from shapely.geometry.base import BaseGeometry

from csp.tasks.base import (
    Action,
    FamilyOffers,
    IllegalAction,
    Instance,
    MysteryTask,
    ParseError,
    Plan,
    PublishedFigures,
    RankingHint,
    Reference,
    RejectedInstance,
    ReplayableTask,
    Scoring,
    Task,
    TaskSpec,
    Verdict,
    register,
)
from csp.tasks.offers import Bench, Drawing, MutationHook
from csp.tasks.parsing import DuplicateKey, first_json_value
from csp.tasks.shape_formation import exact as shape_exact
from csp.tasks.shape_formation import plan as shape_plan
from csp.tasks.shape_formation import slots as _shape_slots
from csp.tasks.shape_formation.outline import Outline
from csp.tasks.shape_formation.ranking import reference_order

XY = tuple[float, float]
COLOURS = ["red", "blue", "green", "yellow"]
_TRIES = 200  # placement draws per item before a whole draw is rejected


class ShapeBox(BaseModel):
    model_config = ConfigDict(extra="forbid")
    color: str
    position: XY


class ShapeBowl(BaseModel):
    model_config = ConfigDict(extra="forbid")
    center: XY
    radius: float = Field(gt=0)


class CircleShape(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["circle"] = "circle"
    color: str
    center: XY
    radius: float = Field(gt=0)


class PolygonShape(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["polygon"] = "polygon"
    color: str
    vertices: list[XY] = Field(min_length=3)


class LineShape(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["line"] = "line"
    color: str
    start: XY
    end: XY


Shape = Annotated[CircleShape | PolygonShape | LineShape, Field(discriminator="type")]


class ShapeArm(BaseModel):
    model_config = ConfigDict(extra="forbid")
    home: XY
    v_max: float = Field(gt=0)
    handle_time: float = Field(ge=0)


class ShapeFormationInstance(Instance):
    """A table with boxes, bowls and target shapes, the arm and the rule numbers (metres, seconds)."""

    table: tuple[float, float, float, float]
    box_size: float = Field(gt=0)
    boxes: dict[str, ShapeBox]
    bowls: dict[str, ShapeBowl]
    shapes: list[Shape]
    arm: ShapeArm
    t_max: float = Field(gt=0)
    phases: int = Field(gt=0, description="phases of each closed outline's grid of points")
    on_shape_tolerance: float = Field(ge=0, description="a place this close to a grid point is read as that point")
    spacing_band: tuple[float, float] = Field(description="the band every gap along an outline, over the even gap, "
                                              "lies in for any valid plan (implied by the grid points; stated so "
                                              "outside checkers reading the task card's fields can use it)")
    _slots: list[list[XY]] | None = PrivateAttr(default=None)  # candidate slots, computed once


class Move(BaseModel):
    model_config = ConfigDict(extra="forbid")
    box: str
    place: XY


class ShapeFormationPlan(Plan):
    """The moves in the order the arm performs them."""

    moves: list[Move]


class ShapeFormationLimits(BaseModel):
    """The numbers shared by every tier (the spec's `limits`)."""

    model_config = ConfigDict(extra="forbid")
    table: tuple[float, float, float, float]
    box_size: float
    home: XY
    v_max: float
    handle_time: float
    on_shape_tolerance: float
    phases: int
    gap: tuple[float, float]  # range of the even gap between neighbouring points
    bowl_radius: tuple[float, float]
    shape_clearance: float  # least distance between two filled shapes


class ShapeFormationTier(BaseModel):
    """One tier of the spec: the shapes, boxes per shape, bowls and the time limit (fixed or a factor)."""

    model_config = ConfigDict(extra="forbid")
    shapes: list[Literal["circle", "triangle", "square", "line"]]
    boxes: list[int]
    bowls: int
    t_max: float | None = None  # a fixed time limit, or
    t_factor: float | None = None  # the limit as this factor of the reference's time (rounded up to 0.1 s)

    @model_validator(mode="after")
    def _one_time_limit(self) -> ShapeFormationTier:
        if (self.t_max is None) == (self.t_factor is None):
            raise ValueError("needs exactly one of t_max and t_factor")
        return self


# -- geometry of an instance -------------------------------------------------------------------
def outline_of(shape: CircleShape | PolygonShape | LineShape) -> Outline:
    if isinstance(shape, CircleShape):
        return Outline.circle(shape.center, shape.radius)
    if isinstance(shape, PolygonShape):
        return Outline.polygon(list(shape.vertices))
    return Outline.line(shape.start, shape.end)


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


def scene_of(inst: ShapeFormationInstance) -> shape_plan.Scene:
    return shape_plan.Scene(
        table=inst.table, size=inst.box_size,
        boxes={n: (b.color, b.position) for n, b in inst.boxes.items()},
        bowls=[(b.center, b.radius) for b in inst.bowls.values()],
        outlines=[(s.color, outline_of(s)) for s in inst.shapes],
        home=inst.arm.home, v_max=inst.arm.v_max, handle=inst.arm.handle_time,
    )


def _fmt(p: XY) -> str:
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
            return Finding(Verdict.fail("off_grid", f"move {k}: {name} placed at {_fmt(m.place)} is not within "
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
            return Finding(Verdict.fail("off_table", f"move {k}: {name} placed at {_fmt(place)} is not entirely on "
                                        f"the table {list(inst.table)}", step=k), [name])
        bowl = shape_plan.touches_bowl(scene, place)
        if bowl is not None:
            bname = list(inst.bowls)[bowl]
            return Finding(Verdict.fail("on_bowl", f"move {k}: {name} placed at {_fmt(place)} touches {bname}",
                                        step=k), [name])
        for other, q in where.items():
            if other != name and shape_plan.overlaps(place, q, inst.box_size):
                return Finding(Verdict.fail("overlap", f"move {k}: {name} placed at {_fmt(place)} overlaps {other} "
                                            f"at {_fmt(q)}", step=k), [name, other])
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
            return Finding(Verdict.fail("off_shape", f"{name} at {_fmt(b.position)} is never moved and is not on a "
                                        f"point of the {inst.shapes[i].color} {inst.shapes[i].type}'s phase"), [name])
    return Finding(Verdict.ok(cost=round(t, 6), moves=float(len(plan.moves))), [])


# -- parsing -----------------------------------------------------------------------------------
def _number(x: Any) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)


def parse_moves(text: str) -> ShapeFormationPlan | ParseError:
    try:
        data = first_json_value(text, reject_duplicate_keys=True)
    except DuplicateKey as exc:
        return ParseError(code="duplicate_key", message=f"an object in the answer repeats the key {exc}")
    except ValueError as exc:
        return ParseError(code="malformed", message=f"no JSON list of moves found: {exc}")
    if isinstance(data, dict) and "moves" in data:
        data = data["moves"]
    if not isinstance(data, list):
        return ParseError(code="malformed", message="the answer must be a JSON list of moves")
    moves = []
    for k, item in enumerate(data):
        if not isinstance(item, dict) or not isinstance(item.get("box"), str) or "place" not in item:
            return ParseError(code="wrong_type", message=f"move {k} must be an object with a string \"box\" and "
                              "a \"place\" [x, y]")
        place = item["place"]
        if not isinstance(place, list | tuple) or len(place) != 2 or not all(_number(c) for c in place):
            return ParseError(code="wrong_type", message=f"move {k}: \"place\" must be two finite numbers [x, y]")
        moves.append(Move(box=item["box"], place=(float(place[0]), float(place[1]))))
    return ShapeFormationPlan(moves=moves)


# -- generation --------------------------------------------------------------------------------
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


def _points_of_two_shapes_overlap(inst: ShapeFormationInstance) -> bool:
    grids = [[q for phase in g for q in phase] for g in grids_of(inst)]
    return any(shape_plan.overlaps(p, q, inst.box_size)
               for i in range(len(grids)) for j in range(i + 1, len(grids)) for p in grids[i] for q in grids[j])


@dataclass(frozen=True)
class Solved:
    """A reference plan on grid points with its cost, a lower bound on every valid plan and the proof status."""

    moves: list[Move]
    cost: float
    lower_bound: float
    proven: bool
    status: str
    seconds: float


_SOLVED: dict[str, Solved] = {}  # the generator's solve, reused when freezing stores the reference


def _problem_key(inst: ShapeFormationInstance) -> str:
    # The time limit is left out: the reference is solved before the limit is set from it.
    data = inst.model_dump(mode="json", exclude={"id", "seed", "tier", "reference", "t_max"})
    return repr(sorted(data.items()))


def solve_reference(inst: ShapeFormationInstance) -> Solved | None:
    """The exact planner (CP-SAT, hinted with the fast planner's plan) on grid points; deterministic."""
    key = _problem_key(inst)
    if key in _SOLVED:
        return _SOLVED[key]
    began = time.perf_counter()
    scene = scene_of(inst)
    hint = shape_plan.reference(scene, inst.phases)
    exact = shape_exact.solve_exact(scene, inst.phases, hint)
    if exact is not None:
        order, placement = exact.order, exact.placement
    elif hint is not None:
        order, placement = hint
    else:
        return None
    moves = [Move(box=n, place=placement[n]) for n in order]
    travel = sum(math.dist(a, b) for a, b in _legs(inst, moves))
    cost = travel / inst.arm.v_max + 2 * inst.arm.handle_time * len(moves)
    bound = max(exact.lower_bound if exact else 0.0, shape_plan.lower_bound(scene, 0.0))
    proven = exact is not None and exact.optimal and cost - bound <= 1e-6
    solved = Solved(moves=moves, cost=cost, lower_bound=min(bound, cost), proven=proven,
                    status=exact.status if exact else "no CP-SAT plan", seconds=time.perf_counter() - began)
    _SOLVED[key] = solved
    return solved


def _legs(inst: ShapeFormationInstance, moves: list[Move]) -> list[tuple[XY, XY]]:
    legs, pos = [], inst.arm.home
    for m in moves:
        start = inst.boxes[m.box].position
        legs += [(pos, start), (start, m.place)]
        pos = m.place
    return legs


# -- incremental interface ---------------------------------------------------------------------
@dataclass(frozen=True)
class StepState:
    """The arm's clock and position and the boxes placed so far as (box, shape index, slot index)."""

    time: float
    gripper: XY
    placed: tuple[tuple[str, int, int], ...]


def candidate_slots(inst: ShapeFormationInstance) -> list[list[XY]]:
    """Per shape, the placement library offered to step-wise methods (csp.tasks.shape_formation.slots: n even
    points per phase from the shape's geometry alone); slot k of shape i is in phase k // n."""
    if inst._slots is None:
        inst._slots = [s.points for s in _shape_slots.library(inst, [outline_of(sh) for sh in inst.shapes])]
    return inst._slots


def _box_count(inst: ShapeFormationInstance, colour: str) -> int:
    return sum(b.color == colour for b in inst.boxes.values())


def _action(name: str, shape_index: int, slot: int, place: XY) -> Action:
    text = json.dumps({"box": name, "place": [place[0], place[1]]})
    return Action(text=text, robot="arm", data={"box": name, "shape": shape_index, "slot": slot,
                                                 "place": [place[0], place[1]]})


# -- the task ----------------------------------------------------------------------------------
# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _drawing() -> Drawing:
    from csp.tasks.shape_formation import drawing

    return drawing


def _mutations() -> MutationHook:
    from csp.tasks.shape_formation import mutations

    return mutations.canonical_mutations


def _bench() -> Bench:
    from csp.tasks.shape_formation import bench

    return bench


@register
class ShapeFormation(Task[ShapeFormationInstance, ShapeFormationPlan],
                     ReplayableTask[ShapeFormationInstance, ShapeFormationPlan], MysteryTask[ShapeFormationInstance]):
    """Shape Formation (defined by this project; nothing was published)."""

    name = "shape_formation"
    title = "Shape Formation"
    offers = FamilyOffers(
        drawing=_drawing, mutations=_mutations, bench=_bench,
        # Table I of the paper (GPT-4o), this family's row.
        published_figures=PublishedFigures(row=6, success_pct={
            "csp": 41.4, "only_question": 8.6, "code_answer": 11.4, "code_interpreter": 37.1,
            "saycan": 7.9, "hmas2": 12.9, "csp_no_complexity": 7.1, "csp_no_checker": 10.0}))
    instance_model = ShapeFormationInstance
    plan_model = ShapeFormationPlan
    tier_model = ShapeFormationTier
    limits_model = ShapeFormationLimits
    motion = True
    step_limit = 30

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> ShapeFormationInstance:
        return generate_instance(spec, tier, seed, instance_id)

    def symmetry_key(self, instance: ShapeFormationInstance) -> str:
        """Each shape's geometry with the starts of its boxes, and the bowls, all without names:
        colours, boxes and bowls are only names."""
        inst = instance
        shapes = sorted(repr((sh.model_dump(mode="json", exclude={"color"}),
                              sorted(b.position for b in inst.boxes.values() if b.color == sh.color)))
                        for sh in inst.shapes)
        bowls = sorted((b.center, b.radius) for b in inst.bowls.values())
        rest = inst.model_dump(mode="json", exclude={"id", "seed", "tier", "reference", "boxes", "bowls", "shapes"})
        return repr((shapes, bowls, sorted(rest.items())))

    def mystery_vocabulary(self, instance: ShapeFormationInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["robot", "arm", "box", "bowl", "table", "gripper", "pick", "place", "placed", "move", "moved", "colour",
                "shape", "outline", "footprint", "circle", "line", "polygon", *sorted({b.color for b in instance.boxes.values()})]

    def prompt(self, instance: ShapeFormationInstance) -> str:
        inst = instance
        x0, y0, x1, y1 = inst.table
        lines = [
            "A robot arm must arrange colour boxes on a table into target shapes. Units: metres and seconds.",
            f"Table: x from {x0:g} to {x1:g}, y from {y0:g} to {y1:g}. Every box has a square, axis-aligned "
            f"footprint of side {inst.box_size:g} centred at its position.",
            "", "Boxes (name: colour, position):",
        ]
        lines += [f"- {n}: {b.color}, {_fmt(b.position)}" for n, b in inst.boxes.items()]
        lines += ["", "Bowls (footprints must never touch them): "]
        lines += [f"- {n}: centre {_fmt(b.center)}, radius {b.radius:g}" for n, b in inst.bowls.items()] or ["- none"]
        lines += ["", "Target shapes (all boxes of a colour go on that colour's outline):"]
        for sh in inst.shapes:
            n = sum(b.color == sh.color for b in inst.boxes.values())
            if isinstance(sh, CircleShape):
                what = f"circle, centre {_fmt(sh.center)}, radius {sh.radius:g}"
            elif isinstance(sh, PolygonShape):
                what = "polygon with vertices " + ", ".join(_fmt(v) for v in sh.vertices) + " (closed outline)"
            else:
                what = f"line segment from {_fmt(sh.start)} to {_fmt(sh.end)}"
            lines.append(f"- {sh.color} ({n} boxes): {what}")
        p = inst.phases
        lines += [
            "",
            f"The arm's gripper starts at {_fmt(inst.arm.home)} and moves in straight lines at {inst.arm.v_max:g} m/s. "
            f"Each pick and each place takes {inst.arm.handle_time:g} s. A move travels from the gripper's position "
            "to the box, picks it, carries it to its new place and puts it down. Time limit: "
            f"{inst.t_max:g} s for the whole plan.",
            "",
            "Grid points: the boxes of a shape with n boxes end on n points spread evenly along its outline.",
            "- On a line the n points run from one end to the other, one even gap (length / (n - 1)) apart.",
            "- On a circle or polygon the even gap is perimeter / n. Arc length is measured along the outline from its "
            "origin: on a circle the point at angle 0 (centre + [radius, 0]), running counter-clockwise; on a polygon "
            "its first vertex, running through the vertices in the order listed. For a phase j in "
            f"0..{p - 1}, the points sit at arc lengths (j + 0.5) / {p} x even gap + i x even gap, i = 0..n-1. "
            "All boxes of a shape use the same phase, each on its own point.",
            "",
            "Rules:",
            f"- Every place is a grid point of the box's colour: a place within {inst.on_shape_tolerance:g} of a grid "
            "point is read as that point (rules and time are judged at the point).",
            "- At the end every box is on its shape's grid, all boxes of a shape on one phase.",
            "- Each box is moved at most once; boxes never moved stay where they are.",
            "- A placed footprint lies entirely on the table, never touches a bowl and never overlaps a footprint "
            "of another box where that box is at that moment (edges may touch).",
            "- The moves, done in order, finish within the time limit.",
            "",
            "Answer with the ordered list of moves as JSON, each {\"box\": NAME, \"place\": [x, y]}, for example "
            "(format only):",
            "<<<[{\"box\": \"" + next(iter(inst.boxes)) + "\", \"place\": [0.5, 0.4]}, ...]>>>",
            "Wrap the final answer in <<< and >>>.",
        ]
        return "\n".join(lines)

    def parse(self, text: str) -> ShapeFormationPlan | ParseError:
        try:
            return parse_moves(text)
        except Exception as exc:  # the parser must never raise on text
            return ParseError(code="malformed", message=f"unreadable answer: {type(exc).__name__}")

    def validate(self, instance: ShapeFormationInstance, plan: ShapeFormationPlan,
                 scoring: Scoring = Scoring.STRICT) -> Verdict:
        # Nothing was published for this task: `paper` scoring is `strict`.
        return examine(instance, plan).verdict

    def solve(self, instance: ShapeFormationInstance, budget_s: float | None = None) -> Reference:
        """The exact planner within its deterministic time (the same result on every machine, so the
        wall budget is not used)."""
        began = time.perf_counter()
        found = solve_reference(instance)
        if found is None:
            raise RejectedInstance(f"{instance.id}: the reference planner finds no plan")
        # Places are the grid points exactly (the step-wise library offers the same points).
        plan = ShapeFormationPlan(moves=found.moves)
        cost = examine(instance, plan).verdict.metrics.get("cost", math.inf)
        # Proven: CP-SAT's bound lies within 4e-7 s of the optimum, under the 1e-6 s resolution of stored
        # costs, so the bound is stored as the cost; otherwise it is rounded down to that resolution.
        proven = found.proven and abs(cost - found.lower_bound) <= 1e-6
        bound = cost if proven else min(math.floor(found.lower_bound * 1e6) / 1e6, cost)
        return Reference(
            answer=self.format_answer(instance, plan), cost=cost, lower_bound=bound,
            bound_method=("A* over phase, assignment of boxes to grid points and move order, search exhausted "
                          "(admissible heuristic)" if proven else
                          f"the larger of the least f-value left open by A* after {shape_exact.EXPANSIONS} "
                          "expansions and: each box moved once (2 handling + distance to its outline / v_max), home "
                          "to the nearest box, the least start-to-outline distance per later empty leg"),
            proven=proven, solver=f"A* ({found.status}) from the phase+hungarian+2opt plan",
            seconds=round(found.seconds if found.seconds else time.perf_counter() - began, 4))

    def format_answer(self, instance: ShapeFormationInstance, plan: ShapeFormationPlan) -> str:
        return json.dumps([{"box": m.box, "place": [m.place[0], m.place[1]]} for m in plan.moves])

    # -- incremental interface: actions place one box on one candidate slot ------------------
    def initial_state(self, instance: ShapeFormationInstance) -> StepState:
        return StepState(time=0.0, gripper=instance.arm.home, placed=())

    def _where(self, inst: ShapeFormationInstance, state: StepState) -> dict[str, XY]:
        slots = candidate_slots(inst)
        where = {n: b.position for n, b in inst.boxes.items()}
        for name, i, k in state.placed:
            where[name] = slots[i][k]
        return where

    def _illegal(self, inst: ShapeFormationInstance, state: StepState, action: Action,
                 where: dict[str, XY] | None = None) -> tuple[str, str] | None:
        data = action.data if isinstance(action.data, dict) else {}
        name, i, k = data.get("box"), data.get("shape"), data.get("slot")
        slots = candidate_slots(inst)
        if name not in inst.boxes:
            return "unknown_box", f"no box {name!r}"
        if any(p[0] == name for p in state.placed):
            return "box_moved_twice", f"{name} was already placed"
        if not isinstance(i, int) or not isinstance(k, int) or not 0 <= i < len(slots) or not 0 <= k < len(slots[i]):
            return "unknown_slot", f"no slot {k!r} on shape {i!r}"
        if inst.shapes[i].color != inst.boxes[name].color:
            return "off_shape", f"{name} is {inst.boxes[name].color}, slot {k} is on the {inst.shapes[i].color} shape"
        if any(p[1] == i and p[2] == k for p in state.placed):
            return "overlap", f"slot {k} of the {inst.shapes[i].color} shape is taken"
        n = _box_count(inst, inst.shapes[i].color)
        if any(p[1] == i and p[2] // n != k // n for p in state.placed):  # the spacing rule: one phase per shape
            return "uneven_spacing", f"slot {k} is not in the phase already used on the {inst.shapes[i].color} shape"
        scene, place = scene_of(inst), slots[i][k]
        if not shape_plan.on_table(scene, place):
            return "off_table", f"slot {_fmt(place)} is off the table"
        if shape_plan.touches_bowl(scene, place) is not None:
            return "on_bowl", f"slot {_fmt(place)} touches a bowl"
        for other, p in (where or self._where(inst, state)).items():
            if other != name and shape_plan.overlaps(place, p, inst.box_size):
                return "overlap", f"{name} at {_fmt(place)} would overlap {other}"
        start = inst.boxes[name].position
        end = state.time + (math.dist(state.gripper, start) + math.dist(start, place)) / inst.arm.v_max \
            + 2 * inst.arm.handle_time
        if end > inst.t_max + 1e-9:
            return "over_time", f"moving {name} would end at {end:.2f} s, after {inst.t_max:g} s"
        return None

    def legal_actions(self, instance: ShapeFormationInstance, state: StepState) -> list[Action]:
        slots = candidate_slots(instance)
        moved = {p[0] for p in state.placed}
        where = self._where(instance, state)
        actions = []
        for name, box in instance.boxes.items():
            if name in moved:
                continue
            for i, shape in enumerate(instance.shapes):
                if shape.color != box.color:
                    continue
                for k, place in enumerate(slots[i]):
                    action = _action(name, i, k, place)
                    if self._illegal(instance, state, action, where) is None:
                        actions.append(action)
        return actions

    def apply_step(self, instance: ShapeFormationInstance, state: StepState, actions: list[Action]) -> StepState:
        if len(actions) != 1:
            raise IllegalAction("one_action_per_step", f"the single arm does one move per step, got {len(actions)}")
        problem = self._illegal(instance, state, actions[0])
        if problem is not None:
            raise IllegalAction(*problem)
        data = actions[0].data
        name, i, k = data["box"], data["shape"], data["slot"]
        place = candidate_slots(instance)[i][k]
        start = instance.boxes[name].position
        t = state.time + (math.dist(state.gripper, start) + math.dist(start, place)) / instance.arm.v_max \
            + 2 * instance.arm.handle_time
        return StepState(time=t, gripper=place, placed=(*state.placed, (name, i, k)))

    def is_goal(self, instance: ShapeFormationInstance, state: StepState) -> bool:
        # Every box on a distinct slot of its own shape fills each shape's even slots exactly.
        return len(state.placed) == len(instance.boxes)

    def distance_to_goal(self, instance: ShapeFormationInstance, state: StepState) -> float:
        """Seconds still needed at least: handling plus loaded travel to the nearest free slot."""
        slots = candidate_slots(instance)
        moved = {p[0] for p in state.placed}
        taken = {(p[1], p[2]) for p in state.placed}
        total = 0.0
        for name, box in instance.boxes.items():
            if name in moved:
                continue
            free = [slots[i][k] for i, sh in enumerate(instance.shapes) if sh.color == box.color
                    for k in range(len(slots[i])) if (i, k) not in taken]
            near = min((math.dist(box.position, p) for p in free), default=0.0)
            total += 2 * instance.arm.handle_time + near / instance.arm.v_max
        return total

    def assemble(self, instance: ShapeFormationInstance, steps: list[list[Action]]) -> str:
        moves = [Move(box=a.data["box"], place=tuple(a.data["place"])) for step in steps for a in step]
        return self.format_answer(instance, ShapeFormationPlan(moves=moves))

    def describe_state(self, instance: ShapeFormationInstance, state: StepState) -> str:
        where = self._where(instance, state)
        moved = {p[0] for p in state.placed}
        waiting = [n for n in instance.boxes if n not in moved]
        return (f"time {state.time:.2f} s of {instance.t_max:g} s; gripper at {_fmt(state.gripper)}; placed: "
                + (", ".join(f"{n} at {_fmt(where[n])}" for n, _i, _k in state.placed) or "none")
                + "; still to move: " + (", ".join(waiting) or "none"))

    def ranking_hint(self, instance: ShapeFormationInstance) -> RankingHint:
        return reference_order(self, instance)

    def plan_steps(self, instance: ShapeFormationInstance, plan: ShapeFormationPlan) -> list[list[Action]]:
        """One move per step, each place matched to the candidate slot at that point."""
        slots = candidate_slots(instance)
        steps = []
        for m in plan.moves:
            found = [(i, k) for i, row in enumerate(slots) for k, p in enumerate(row)
                     if math.dist(p, m.place) <= instance.on_shape_tolerance]  # the canonical reading
            i, k = found[0] if found else (-1, -1)
            steps.append([_action(m.box, i, k, m.place)])
        return steps


__all__ = ["ShapeFormation", "ShapeFormationInstance", "ShapeFormationPlan", "Move", "timeline", "examine",
           "candidate_slots", "outline_of"]
