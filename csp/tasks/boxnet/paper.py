"""The released BoxNet checker (run_BoxNet1_RoboSteer_test.py: score_in_training_set), re-stated.

Reading: the extraction of `csp.published.paper` through `json.loads` (so Python-literal quotes,
code fences and prose fail; a repeated key keeps its first position and its last value). The
value must be a list of objects whose values are strings, else the answer is in the wrong
format. Per step, each key's coordinates are all the numbers `\\d+\\.?\\d*` in it; its value
must match `move\\((.*?),\\s(.*?)\\)` at its start (a space after the comma is required) or the
action is dropped; a destination containing `square` becomes the tuple of its numbers; keys with
equal coordinates keep the later action. Actions then apply one after another to the live state,
square `"{x}_{y}"` from the key's first two numbers:
- an item in the square and a same-colour `target_` in it: box and target are removed;
- an item in the square and a square destination at distance exactly 1 in one coordinate: the
  item (any item, a target too) moves there;
- anything else is skipped.
Success: no item is left anywhere. Cost: the number of steps.
The released code raises (and the evaluation stops) on a key with fewer than two numbers or
naming no square, and on a destination with too few numbers or off the grid when it is reached;
such answers fail here as `published_crash`.
"""

from __future__ import annotations

import json
import re
from typing import Any

from csp.published.paper import crash, extracted, too_long
from csp.tasks.base import Verdict
from csp.tasks.boxnet.models import BoxnetInstance

_NUMBER = re.compile(r"\d+\.?\d*")
_ACTION = re.compile(r"move\((.*?),\s(.*?)\)")


def squares(instance: BoxnetInstance) -> dict[str, list[str]]:
    """The published state: square `"{x}_{y}"` -> the items in it."""
    state: dict[str, list[str]] = {f"{r + 0.5}_{c + 0.5}": [] for r in range(instance.rows) for c in range(instance.cols)}
    for colour, centre in instance.boxes.items():
        state[f"{float(centre[0])}_{float(centre[1])}"].append(f"box_{colour}")
    for colour, centre in instance.targets.items():
        state[f"{float(centre[0])}_{float(centre[1])}"].append(f"target_{colour}")
    return state


def _step_actions(step: dict[str, str]) -> dict[tuple[float, ...], list[Any]]:
    actions: dict[tuple[float, ...], list[Any]] = {}
    for key, value in step.items():
        coordinates = tuple(float(n) for n in _NUMBER.findall(key))
        match = _ACTION.match(value)
        if match:
            item, location = match.groups()
            if "square" in location:
                location = tuple(float(n) for n in _NUMBER.findall(location))
            actions[coordinates] = [item, location]
    return actions


def _apply(state: dict[str, list[str]], arm: tuple[float, ...], item: str, location: Any) -> bool:
    """One action on the live state; True when it changed something. Raises on what the released code raises on."""
    here = f"{arm[0]}_{arm[1]}"
    if (item in state[here] and isinstance(location, str) and location in state[here]
            and item.startswith("box_") and location.startswith("target_") and item[4:] == location[7:]):
        state[here].remove(item)
        state[here].remove(location)
        return True
    if item in state[here] and isinstance(location, tuple):
        if ((abs(arm[0] - location[0]) == 0 and abs(arm[1] - location[1]) == 1)
                or (abs(arm[0] - location[0]) == 1 and abs(arm[1] - location[1]) == 0)):
            there = f"{location[0]}_{location[1]}"
            state[here].remove(item)
            state[there].append(item)
            return True
    return False


def check(instance: BoxnetInstance, text: str) -> Verdict:
    """The released checker's verdict on a response."""
    if (long := too_long(text)) is not None:
        return long
    try:
        plan = json.loads(extracted(text))
        for step in plan:
            for _key, value in step.items():
                _ACTION.match(value)
    except Exception as exc:  # the released code's bare `except`: the response is in the wrong format
        return Verdict.fail("malformed", f"response in the wrong format ({type(exc).__name__})")
    state = squares(instance)
    applied = skipped = 0
    try:
        for step in plan:
            for arm, (item, location) in _step_actions(step).items():
                if _apply(state, arm, item, location):
                    applied += 1
                else:
                    skipped += 1
    except (IndexError, KeyError) as exc:
        return crash(f"{type(exc).__name__}: {exc}")
    left = sum(len(items) for items in state.values())
    if left:
        boxes = sorted(i for items in state.values() for i in items if i.startswith("box_"))
        return Verdict.fail("boxes_left", f"after {len(plan)} steps items remain: {', '.join(boxes) or 'targets'}",
                            None, boxes_left=float(len(boxes)), skipped_actions=float(skipped))
    return Verdict.ok(f"all boxes in their targets in {len(plan)} steps ({skipped} actions skipped)",
                      cost=float(len(plan)), actions=float(applied), skipped_actions=float(skipped))
