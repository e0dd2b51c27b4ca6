"""Shape Formation's step-wise interface (SayCan, HMAS-2): the state, the placement library offered as
actions (`csp.tasks.shape_formation.slots`), each action's legality under the move rules, and the step."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

from csp.tasks.base import Action, IllegalAction
from csp.tasks.shape_formation import plan as shape_plan
from csp.tasks.shape_formation import slots as _shape_slots
from csp.tasks.shape_formation.models import XY, ShapeFormationInstance, ShapeFormationPlan
from csp.tasks.shape_formation.rules import fmt_point, outline_of, scene_of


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


def slot_action(name: str, shape_index: int, slot: int, place: XY) -> Action:
    """The action placing box `name` on slot `slot` of shape `shape_index`, at `place`."""
    text = json.dumps({"box": name, "place": [place[0], place[1]]})
    return Action(text=text, robot="arm", data={"box": name, "shape": shape_index, "slot": slot,
                                                 "place": [place[0], place[1]]})


def initial_state(inst: ShapeFormationInstance) -> StepState:
    """The clock at 0, the gripper at home, no box placed."""
    return StepState(time=0.0, gripper=inst.arm.home, placed=())


def positions(inst: ShapeFormationInstance, state: StepState) -> dict[str, XY]:
    """Where every box is in `state`: placed boxes on their slots, the others at their starts."""
    slots = candidate_slots(inst)
    where = {n: b.position for n, b in inst.boxes.items()}
    for name, i, k in state.placed:
        where[name] = slots[i][k]
    return where


def illegal(inst: ShapeFormationInstance, state: StepState, action: Action,
            where: dict[str, XY] | None = None) -> tuple[str, str] | None:
    """The (code, reason) of the first move rule `action` breaks in `state`, or None when it is legal."""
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
        return "off_table", f"slot {fmt_point(place)} is off the table"
    if shape_plan.touches_bowl(scene, place) is not None:
        return "on_bowl", f"slot {fmt_point(place)} touches a bowl"
    for other, p in (where or positions(inst, state)).items():
        if other != name and shape_plan.overlaps(place, p, inst.box_size):
            return "overlap", f"{name} at {fmt_point(place)} would overlap {other}"
    start = inst.boxes[name].position
    end = state.time + (math.dist(state.gripper, start) + math.dist(start, place)) / inst.arm.v_max \
        + 2 * inst.arm.handle_time
    if end > inst.t_max + 1e-9:
        return "over_time", f"moving {name} would end at {end:.2f} s, after {inst.t_max:g} s"
    return None


def legal_actions(inst: ShapeFormationInstance, state: StepState) -> list[Action]:
    """Every placement of a box not yet moved on a slot of its shape that breaks no move rule."""
    slots = candidate_slots(inst)
    moved = {p[0] for p in state.placed}
    where = positions(inst, state)
    actions = []
    for name, box in inst.boxes.items():
        if name in moved:
            continue
        for i, shape in enumerate(inst.shapes):
            if shape.color != box.color:
                continue
            for k, place in enumerate(slots[i]):
                action = slot_action(name, i, k, place)
                if illegal(inst, state, action, where) is None:
                    actions.append(action)
    return actions


def apply_step(inst: ShapeFormationInstance, state: StepState, actions: list[Action]) -> StepState:
    """The state after one legal placement; raises IllegalAction with the rule's code otherwise."""
    if len(actions) != 1:
        raise IllegalAction("one_action_per_step", f"the single arm does one move per step, got {len(actions)}")
    problem = illegal(inst, state, actions[0])
    if problem is not None:
        raise IllegalAction(*problem)
    data = actions[0].data
    name, i, k = data["box"], data["shape"], data["slot"]
    place = candidate_slots(inst)[i][k]
    start = inst.boxes[name].position
    t = state.time + (math.dist(state.gripper, start) + math.dist(start, place)) / inst.arm.v_max \
        + 2 * inst.arm.handle_time
    return StepState(time=t, gripper=place, placed=(*state.placed, (name, i, k)))


def distance_to_goal(inst: ShapeFormationInstance, state: StepState) -> float:
    """Seconds still needed at least: handling plus loaded travel to the nearest free slot."""
    slots = candidate_slots(inst)
    moved = {p[0] for p in state.placed}
    taken = {(p[1], p[2]) for p in state.placed}
    total = 0.0
    for name, box in inst.boxes.items():
        if name in moved:
            continue
        free = [slots[i][k] for i, sh in enumerate(inst.shapes) if sh.color == box.color
                for k in range(len(slots[i])) if (i, k) not in taken]
        near = min((math.dist(box.position, p) for p in free), default=0.0)
        total += 2 * inst.arm.handle_time + near / inst.arm.v_max
    return total


def describe_state(inst: ShapeFormationInstance, state: StepState) -> str:
    """The clock, the gripper, the boxes placed and those still to move."""
    where = positions(inst, state)
    moved = {p[0] for p in state.placed}
    waiting = [n for n in inst.boxes if n not in moved]
    return (f"time {state.time:.2f} s of {inst.t_max:g} s; gripper at {fmt_point(state.gripper)}; placed: "
            + (", ".join(f"{n} at {fmt_point(where[n])}" for n, _i, _k in state.placed) or "none")
            + "; still to move: " + (", ".join(waiting) or "none"))


def plan_steps(inst: ShapeFormationInstance, plan: ShapeFormationPlan) -> list[list[Action]]:
    """One move per step, each place matched to the candidate slot at that point."""
    slots = candidate_slots(inst)
    steps = []
    for m in plan.moves:
        found = [(i, k) for i, row in enumerate(slots) for k, p in enumerate(row)
                 if math.dist(p, m.place) <= inst.on_shape_tolerance]  # the canonical reading
        i, k = found[0] if found else (-1, -1)
        steps.append([slot_action(m.box, i, k, m.place)])
    return steps
