"""Shape Formation's question and answer: the prompt every method is given, the answer's JSON format,
and reading an answer into moves (`malformed`, `wrong_type` and `duplicate_key` when it cannot be read)."""

from __future__ import annotations

import json
import math
from typing import Any

from csp.tasks.base import ParseError
from csp.tasks.parsing import DuplicateKey, first_json_value
from csp.tasks.shape_formation.models import (
    CircleShape,
    Move,
    PolygonShape,
    ShapeFormationInstance,
    ShapeFormationPlan,
)
from csp.tasks.shape_formation.rules import fmt_point


def prompt_text(inst: ShapeFormationInstance) -> str:
    """The prompt: the table, boxes, bowls and target shapes, then the arm, the grid points, the rules and
    the answer format."""
    return "\n".join(_scene_lines(inst) + _rule_lines(inst))


def _scene_lines(inst: ShapeFormationInstance) -> list[str]:
    """The table, the boxes, the bowls and the target shapes."""
    x0, y0, x1, y1 = inst.table
    lines = [
        "A robot arm must arrange colour boxes on a table into target shapes. Units: metres and seconds.",
        f"Table: x from {x0:g} to {x1:g}, y from {y0:g} to {y1:g}. Every box has a square, axis-aligned "
        f"footprint of side {inst.box_size:g} centred at its position.",
        "", "Boxes (name: colour, position):",
    ]
    lines += [f"- {n}: {b.color}, {fmt_point(b.position)}" for n, b in inst.boxes.items()]
    lines += ["", "Bowls (footprints must never touch them): "]
    lines += [f"- {n}: centre {fmt_point(b.center)}, radius {b.radius:g}" for n, b in inst.bowls.items()] or ["- none"]
    lines += ["", "Target shapes (all boxes of a colour go on that colour's outline):"]
    for sh in inst.shapes:
        n = sum(b.color == sh.color for b in inst.boxes.values())
        if isinstance(sh, CircleShape):
            what = f"circle, centre {fmt_point(sh.center)}, radius {sh.radius:g}"
        elif isinstance(sh, PolygonShape):
            what = "polygon with vertices " + ", ".join(fmt_point(v) for v in sh.vertices) + " (closed outline)"
        else:
            what = f"line segment from {fmt_point(sh.start)} to {fmt_point(sh.end)}"
        lines.append(f"- {sh.color} ({n} boxes): {what}")
    return lines


def _rule_lines(inst: ShapeFormationInstance) -> list[str]:
    """The arm, the grid points, the rules and the answer format."""
    p = inst.phases
    return [
        "",
        f"The arm's gripper starts at {fmt_point(inst.arm.home)} and moves in straight lines at {inst.arm.v_max:g} m/s. "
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


def format_moves(plan: ShapeFormationPlan) -> str:
    """The answer's JSON: the moves in order, each {"box": NAME, "place": [x, y]}."""
    return json.dumps([{"box": m.box, "place": [m.place[0], m.place[1]]} for m in plan.moves])


def _number(x: Any) -> bool:
    """A finite JSON number (a boolean is none)."""
    return isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)


def parse_moves(text: str) -> ShapeFormationPlan | ParseError:
    """The moves of the answer's first JSON value (a list, or an object holding one under "moves")."""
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

