"""Shape Formation: one arm moves colour boxes onto target outlines, spread evenly, within a time limit.

A table holds colour boxes (axis-aligned square footprints of side `box_size`), bowls (disks)
and one target shape per colour: a circle, a polygon or a line. The arm's gripper starts at
`arm.home`, travels in straight lines at `arm.v_max` and spends `arm.handle_time` on each pick
and on each place. Answer: a JSON list of moves `{"box": "red_1", "place": [x, y]}` done in
order; each move travels from the gripper's position to the box, picks it, carries it to
`place` and puts it down there. The arm does not return home. Cost: the plan's total time.

Rules. Every box belongs to the shape of its colour (each colour in the instance has exactly one
shape); a box never moved stays where it started. A box is moved at most once. Each placement is
judged against the table at that moment: boxes already placed sit at their places and boxes not
yet moved at their starts (start positions are legal footprints by construction).

Validator codes, checked move by move in order, then on the final layout (first violation wins;
`step` is the 0-based index of the move, None for a box never moved):
- `unknown_box`: a move names a box not in the instance.
- `box_moved_twice`: a move picks a box that an earlier move already placed.
- `off_table`: the placed footprint is not entirely on the table.
- `on_bowl`: the placed footprint touches a bowl (its distance to the bowl's centre <= radius).
- `overlap`: the placed footprint's interior meets another box's footprint (edges may touch).
- `over_time`: the move ends after `t_max`.
- `off_shape`: after the last move, a box's centre is farther than `on_shape_tolerance` from
  the outline of its colour's shape.
- `uneven_spacing`: along some outline, a gap between neighbouring boxes (by arc length of
  their nearest outline points; cyclic on circles and polygons) divided by the even gap
  (perimeter / n, or length / (n - 1) on a line) lies outside `spacing_band`.
Parse failures: `malformed` (no JSON list of moves), `wrong_type` (a move that is not an
object with a string `box` and a `place` of two finite numbers), `duplicate_key` (an object
repeating a key).

Scorings: nothing was published for this task, so `paper` applies exactly the `strict` rules.

Reference solver: per shape, n even slots (a line's include both ends); on circles and polygons
the phase (rotation) is chosen among 48 fractions of the even gap as the one whose slots are all
on the table and clear of bowls and of each other with 4 mm to spare and whose optimal
box-to-slot assignment (Hungarian, scipy `linear_sum_assignment`, on straight-line distance)
is cheapest, with 5 cm charged per slot covering some box's start (such slots force an order).
Moves are ordered nearest-ready-box first (a box goes only once every box whose start lies under
its slot has left), then improved by 2-opt reversals and single-box relocations that keep those
precedences. Lower bound (holds for every valid plan): each box whose start is farther than the
tolerance d_b from its outline must be moved once, costing 2 handle_time plus at least
(d_b - tolerance) / v_max of loaded travel; the first empty leg is at least the nearest box's
distance from home; each later empty leg runs from a placed box (within the tolerance of an
outline) to a start, so it is at least min over boxes of (distance of its start to the nearest
outline - tolerance). `proven` is true only when the reference meets that bound.
"""

from __future__ import annotations

import json
import math
import random
import time
from dataclasses import dataclass
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationError

from csp.solvers import shape_plan
from csp.solvers.shape_outline import Outline
from csp.tasks import _shape_slots
from csp.tasks.base import (
    Action,
    IllegalAction,
    Instance,
    ParseError,
    Plan,
    Reference,
    RejectedInstance,
    Scoring,
    Task,
    TaskSpec,
    Verdict,
    register,
)
from csp.tasks.parsing import DuplicateKey, first_json_value

XY = tuple[float, float]
COLOURS = ["red", "blue", "green", "yellow"]
_TRIES = 200  # placement draws per item before a whole draw is rejected


class BoxSpec(BaseModel):
    model_config = ConfigDict(extra="forbid")
    color: str
    position: XY


class BowlSpec(BaseModel):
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


class ArmSpec(BaseModel):
    model_config = ConfigDict(extra="forbid")
    home: XY
    v_max: float = Field(gt=0)
    handle_time: float = Field(ge=0)


class ShapeFormationInstance(Instance):
    """A table with boxes, bowls and target shapes, the arm and the rule numbers (metres, seconds)."""

    table: tuple[float, float, float, float]
    box_size: float = Field(gt=0)
    boxes: dict[str, BoxSpec]
    bowls: dict[str, BowlSpec]
    shapes: list[Shape]
    arm: ArmSpec
    t_max: float = Field(gt=0)
    on_shape_tolerance: float = Field(ge=0)
    spacing_band: tuple[float, float]
    _slots: list[list[XY]] | None = PrivateAttr(default=None)  # candidate slots, computed once


class Move(BaseModel):
    model_config = ConfigDict(extra="forbid")
    box: str
    place: XY


class ShapeFormationPlan(Plan):
    """The moves in the order the arm performs them."""

    moves: list[Move]


class _Limits(BaseModel):
    """The numbers shared by every tier (the spec's `limits`)."""

    model_config = ConfigDict(extra="forbid")
    table: tuple[float, float, float, float]
    box_size: float
    home: XY
    v_max: float
    handle_time: float
    on_shape_tolerance: float
    spacing_band: tuple[float, float]
    gap: tuple[float, float]  # range of the even gap between neighbouring slots
    bowl_radius: tuple[float, float]
    shape_clearance: float  # least distance between two filled shapes


class _Tier(BaseModel):
    model_config = ConfigDict(extra="forbid")
    shapes: list[Literal["circle", "triangle", "square", "line"]]
    boxes: list[int]
    bowls: int
    t_max: float


# -- geometry of an instance -------------------------------------------------------------------
def outline_of(shape: CircleShape | PolygonShape | LineShape) -> Outline:
    if isinstance(shape, CircleShape):
        return Outline.circle(shape.center, shape.radius)
    if isinstance(shape, PolygonShape):
        return Outline.polygon(list(shape.vertices))
    return Outline.line(shape.start, shape.end)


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


def examine(inst: ShapeFormationInstance, plan: ShapeFormationPlan) -> Finding:
    """Apply every rule in the documented order; the first violation wins."""
    scene = scene_of(inst)
    where = {n: b.position for n, b in inst.boxes.items()}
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
        if not shape_plan.on_table(scene, m.place):
            return Finding(Verdict.fail("off_table", f"move {k}: {name} placed at {_fmt(m.place)} is not entirely on "
                                        f"the table {list(inst.table)}", step=k), [name])
        bowl = shape_plan.touches_bowl(scene, m.place)
        if bowl is not None:
            bname = list(inst.bowls)[bowl]
            return Finding(Verdict.fail("on_bowl", f"move {k}: {name} placed at {_fmt(m.place)} touches {bname}",
                                        step=k), [name])
        for other, p in where.items():
            if other != name and shape_plan.overlaps(m.place, p, inst.box_size):
                return Finding(Verdict.fail("overlap", f"move {k}: {name} placed at {_fmt(m.place)} overlaps {other} "
                                            f"at {_fmt(p)}", step=k), [name, other])
        start = where[name]
        t += (math.dist(pos, start) + math.dist(start, m.place)) / v + 2 * h
        if t > inst.t_max + 1e-9:
            return Finding(Verdict.fail("over_time", f"move {k} ({name}) ends at {t:.2f} s, after the time limit "
                                        f"{inst.t_max:g} s", step=k), [name])
        where[name] = m.place
        placed_at[name] = k
        pos = m.place
    outlines = {s.color: (i, outline_of(s)) for i, s in enumerate(inst.shapes)}
    for name, b in inst.boxes.items():
        i, outline = outlines[b.color]
        d = outline.distance(where[name])
        if d > inst.on_shape_tolerance + 1e-9:
            moved = f"placed by move {placed_at[name]}" if name in placed_at else "never moved"
            return Finding(Verdict.fail("off_shape", f"{name} at {_fmt(where[name])} ({moved}) is {d:.3f} m from the "
                                        f"{inst.shapes[i].type} of colour {b.color}, more than the tolerance "
                                        f"{inst.on_shape_tolerance:g} m", step=placed_at.get(name)), [name])
    lo, hi = inst.spacing_band
    for shape in inst.shapes:
        outline = outline_of(shape)
        names = [n for n, b in inst.boxes.items() if b.color == shape.color]
        params = {n: outline.project(where[n]) for n in names}
        even = outline.even_gap(len(names))
        ordered = sorted(names, key=lambda n: params[n])
        gaps = outline.gaps([params[n] for n in ordered])
        for j, g in enumerate(gaps):
            ratio = g / even
            if not lo - 1e-9 <= ratio <= hi + 1e-9:
                a, b = ordered[j], ordered[(j + 1) % len(ordered)]
                return Finding(Verdict.fail("uneven_spacing", f"on the {shape.color} {shape.type}, the gap between {a} "
                                            f"and {b} is {g:.3f} m, {ratio:.2f} times the even gap {even:.3f} m "
                                            f"(allowed {lo:g} to {hi:g})"), [a, b])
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


def _draw_shape(rng: random.Random, kind: str, color: str, n: int, lim: _Limits) -> CircleShape | PolygonShape | LineShape:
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
    try:
        lim = _Limits.model_validate(spec.limits)
        params = _Tier.model_validate(spec.tiers[tier - 1])
    except ValidationError as exc:
        raise ValueError(f"shape_formation spec: {exc.errors()[0]['msg']}") from exc
    rng = random.Random(seed)
    table, s = lim.table, lim.box_size
    shapes: list[CircleShape | PolygonShape | LineShape] = []
    regions = []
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
    bowls: dict[str, BowlSpec] = {}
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
            if all(shape_plan.legal_phases(trial, outline_of(sh), n) for sh, n in zip(shapes, params.boxes, strict=True)):
                break
        else:
            raise RejectedInstance("no room for a bowl")
        bowls[f"bowl_{k + 1}"] = BowlSpec(center=center, radius=radius)
    boxes: dict[str, BoxSpec] = {}
    for shape, n in zip(shapes, params.boxes, strict=True):
        for j in range(n):
            for _try in range(_TRIES):
                p = _uniform_point(rng, table, s / 2)
                clear = all(shape_plan.square_disk_distance(p, s, b.center) > b.radius + 0.005 for b in bowls.values())
                apart = all(not shape_plan.overlaps(p, q.position, s, 0.005) for q in boxes.values())
                if clear and apart:
                    break
            else:
                raise RejectedInstance("no room for a box")
            boxes[f"{shape.color}_{j + 1}"] = BoxSpec(color=shape.color, position=p)
    inst = ShapeFormationInstance(
        task="shape_formation", id=instance_id, tier=tier, seed=seed, table=table, box_size=s, boxes=boxes,
        bowls=bowls, shapes=shapes, arm=ArmSpec(home=lim.home, v_max=lim.v_max, handle_time=lim.handle_time),
        t_max=params.t_max, on_shape_tolerance=lim.on_shape_tolerance, spacing_band=lim.spacing_band)
    ref = _reference_moves(inst)
    if ref is None:
        raise RejectedInstance("the reference finds no legal slots or order")
    verdict = examine(inst, ShapeFormationPlan(moves=ref)).verdict
    if not verdict.valid:
        raise RejectedInstance(f"the reference plan fails: {verdict.code}")
    return inst


def _reference_moves(inst: ShapeFormationInstance) -> list[Move] | None:
    found = shape_plan.reference(scene_of(inst))
    if found is None:
        return None
    order, placement = found
    return [Move(box=n, place=(round(placement[n][0], 4), round(placement[n][1], 4))) for n in order]


# -- incremental interface ---------------------------------------------------------------------
@dataclass(frozen=True)
class StepState:
    """The arm's clock and position and the boxes placed so far as (box, shape index, slot index)."""

    time: float
    gripper: XY
    placed: tuple[tuple[str, int, int], ...]


def candidate_slots(inst: ShapeFormationInstance) -> list[list[XY]]:
    """Per shape, the placement library offered to step-wise methods (csp.tasks._shape_slots: n even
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
@register
class ShapeFormation(Task[ShapeFormationInstance, ShapeFormationPlan]):
    """Shape Formation (defined by this project; nothing was published)."""

    name = "shape_formation"
    instance_model = ShapeFormationInstance
    plan_model = ShapeFormationPlan

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> ShapeFormationInstance:
        return generate_instance(spec, tier, seed, instance_id)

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
        lo, hi = inst.spacing_band
        lines += [
            "",
            f"The arm's gripper starts at {_fmt(inst.arm.home)} and moves in straight lines at {inst.arm.v_max:g} m/s. "
            f"Each pick and each place takes {inst.arm.handle_time:g} s. A move travels from the gripper's position "
            "to the box, picks it, carries it to its new place and puts it down. Time limit: "
            f"{inst.t_max:g} s for the whole plan.",
            "",
            "Rules:",
            f"- At the end every box's centre lies within {inst.on_shape_tolerance:g} of its colour's outline.",
            f"- The boxes on an outline are spread evenly: each gap between neighbours along the outline (cyclic for "
            f"circles and polygons; a line's boxes run from end to end) is between {lo:g} and {hi:g} times the even gap "
            "(perimeter / n for a closed outline, length / (n - 1) for a line).",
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
        began = time.perf_counter()
        moves = _reference_moves(instance)
        if moves is None:
            raise RejectedInstance(f"{instance.id}: the reference planner finds no plan")
        plan = ShapeFormationPlan(moves=moves)
        verdict = examine(instance, plan).verdict
        cost = verdict.metrics.get("cost", math.inf)
        bound = shape_plan.lower_bound(scene_of(instance), instance.on_shape_tolerance)
        return Reference(
            answer=self.format_answer(instance, plan), cost=cost, lower_bound=round(bound, 6),
            bound_method="each box off its outline moved once (2 handling + distance to its outline band / v_max), "
                         "plus home to the nearest box and the least start-to-outline gap per later empty leg",
            proven=abs(cost - bound) <= 1e-6, solver="even-slots+hungarian+2opt",
            seconds=round(time.perf_counter() - began, 4))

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

    def plan_steps(self, instance: ShapeFormationInstance, plan: ShapeFormationPlan) -> list[list[Action]]:
        """One move per step, each place matched to the candidate slot at that point."""
        slots = candidate_slots(instance)
        steps = []
        for m in plan.moves:
            found = [(i, k) for i, row in enumerate(slots) for k, p in enumerate(row) if math.dist(p, m.place) < 1e-6]
            i, k = found[0] if found else (-1, -1)
            steps.append([_action(m.box, i, k, m.place)])
        return steps


__all__ = ["ShapeFormation", "ShapeFormationInstance", "ShapeFormationPlan", "Move", "timeline", "examine",
           "candidate_slots", "outline_of"]
