"""BoxNet's rules: arm and action spellings read exactly, one action judged against the step's start, the strict verdict."""

from __future__ import annotations

import re

from csp.tasks.base import Verdict
from csp.tasks.boxnet.models import (
    COLOURS,
    BoxnetInstance,
    BoxnetPlan,
    Square,
    agent_name,
    centre_text,
    square_of,
)
from csp.tasks.parsing import canonical_text, read_int

_NUM = r"(-?\d+(?:\.\d*)?|-?\.\d+)"
_AGENT = re.compile(rf"^\s*Agent\s*\[\s*{_NUM}\s*,\s*{_NUM}\s*\]\s*$", re.IGNORECASE | re.ASCII)
_MOVE = re.compile(r"^\s*move\s*\(\s*([A-Za-z0-9_]+)\s*,\s*(.*?)\s*\)\s*$", re.IGNORECASE | re.ASCII)
_SQUARE = re.compile(rf"^square\s*\[\s*{_NUM}\s*,\s*{_NUM}\s*\]$", re.IGNORECASE | re.ASCII)
_TARGET = re.compile(r"^target_([A-Za-z0-9_]+)$", re.IGNORECASE | re.ASCII)


def written_square(instance: BoxnetInstance, x: str, y: str) -> Square | None:
    """The (row, col) whose centre the decimal numbers x, y (as matched by `_NUM`) name exactly, or None.

    Read from the digits, not through float: `0.50000000000000001` is no centre (float would round
    it to 0.5) and a 400-digit number is off the grid (float would make it inf, int(inf) raises).
    """
    rc = []
    for text, size in ((x, instance.rows), (y, instance.cols)):
        whole, _, fraction = text.partition(".")
        if whole.startswith("-") or fraction.rstrip("0") != "5":
            return None  # no centre: negative, or not exactly k + 0.5
        index = read_int(whole or "0")
        if not 0 <= index < size:
            return None
        rc.append(index)
    return rc[0], rc[1]


def action_text(colour: str, dest: Square | None) -> str:
    """`move(box_red, square[x, y])`, or `move(box_red, target_red)` when dest is None."""
    where = f"target_{colour}" if dest is None else f"square{centre_text(dest)}"
    return f"move(box_{colour}, {where})"


# -- state: per colour the box's square, or None once it is in its target ---------------------
State = tuple[Square | None, ...]


def _adjacent(a: Square, b: Square) -> bool:
    return abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1


def strict_action(
    instance: BoxnetInstance, colours: list[str], state: State, key: str, value: str,
    seen: set[Square], moved: dict[str, Square], step: int,
) -> tuple[str, Square | None] | Verdict:
    """Check one action against the start-of-step state: (colour, destination) or a failed verdict."""
    key, value = canonical_text(key), canonical_text(value)
    match = _AGENT.match(key)
    if not match:
        return Verdict.fail("bad_agent", f"step {step}: {key!r} is not an agent name like 'Agent[0.5, 0.5]'", step)
    arm = written_square(instance, match[1], match[2])
    if arm is None:
        return Verdict.fail("agent_off_grid", f"step {step}: {key} is not the arm of a square of the grid", step)
    if arm in seen:
        return Verdict.fail("duplicate_agent", f"step {step}: {agent_name(arm)} is given two actions", step, robot=agent_name(arm))
    seen.add(arm)
    act = _MOVE.match(value)
    if not act:
        return Verdict.fail("bad_action", f"step {step}: {agent_name(arm)}: {value!r} is not 'move(box_colour, destination)'", step, robot=agent_name(arm))
    item, dest_text = act[1].lower(), act[2]
    colour = item[4:] if item.startswith("box_") else ""
    if colour not in colours:
        return Verdict.fail("unknown_box", f"step {step}: {agent_name(arm)}: {item!r} is not a box of this instance", step, robot=agent_name(arm))
    if colour in moved:
        return Verdict.fail("box_moved_twice", f"step {step}: {agent_name(arm)}: box_{colour} is already moved by {agent_name(moved[colour])} in this step", step, robot=agent_name(arm))
    where = state[colours.index(colour)]
    if where is None:
        return Verdict.fail("box_gone", f"step {step}: {agent_name(arm)}: box_{colour} is already in its target", step, robot=agent_name(arm))
    if where != arm:
        return Verdict.fail("box_not_in_square", f"step {step}: {agent_name(arm)}: box_{colour} is in square{centre_text(where)}, not in the arm's square", step, robot=agent_name(arm))
    moved[colour] = arm
    square_match = _SQUARE.match(dest_text)
    if square_match:
        dest = written_square(instance, square_match[1], square_match[2])
        if dest is None:
            return Verdict.fail("destination_off_grid", f"step {step}: {agent_name(arm)}: {dest_text} is not a square of the grid", step, robot=agent_name(arm))
        if not _adjacent(arm, dest):
            return Verdict.fail("not_adjacent", f"step {step}: {agent_name(arm)}: {dest_text} is not a neighbour of square{centre_text(arm)}", step, robot=agent_name(arm))
        return colour, dest
    target = _TARGET.match(dest_text)
    if not target:
        return Verdict.fail("bad_action", f"step {step}: {agent_name(arm)}: destination {dest_text!r} is neither 'square[x, y]' nor 'target_colour'", step, robot=agent_name(arm))
    if target[1].lower() != colour:
        return Verdict.fail("wrong_target", f"step {step}: {agent_name(arm)}: box_{colour} cannot go into {dest_text}", step, robot=agent_name(arm))
    if square_of(instance, instance.targets[colour]) != arm:
        return Verdict.fail("target_not_here", f"step {step}: {agent_name(arm)}: target_{colour} is not in square{centre_text(arm)}", step, robot=agent_name(arm))
    return colour, None


def validate_strict(instance: BoxnetInstance, plan: BoxnetPlan) -> Verdict:
    """The strict verdict: every step's actions judged against the state at its start, then no box left."""
    colours = [c for c in COLOURS if c in instance.boxes]
    state: State = tuple(square_of(instance, instance.boxes[c]) for c in colours)
    actions = 0
    for step, pairs in enumerate(plan.steps):
        seen: set[Square] = set()
        moved: dict[str, Square] = {}
        result: list[tuple[str, Square | None]] = []
        for key, value in pairs:
            checked = strict_action(instance, colours, state, key, value, seen, moved, step)
            if isinstance(checked, Verdict):
                return checked
            result.append(checked)
        new = list(state)
        for colour, dest in result:
            new[colours.index(colour)] = dest
        state = tuple(new)
        actions += len(result)
    left = [f"box_{c}" for c, where in zip(colours, state, strict=True) if where is not None]
    if left:
        return Verdict.fail("boxes_left", f"after {len(plan.steps)} steps {', '.join(left)} not in their targets",
                            None, boxes_left=len(left))
    return Verdict.ok(f"all boxes in their targets in {len(plan.steps)} steps", cost=len(plan.steps), actions=actions)

