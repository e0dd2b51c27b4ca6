"""The released BoxLift checker (run_BoxLift_RoboSteer_test.py: verify_solution), re-stated.

Reading: the extraction of `csp.published.paper`, split on the word `Step` (case-sensitive: a
lowercase `step 1:` is no step); text before the first `Step` is dropped. Only the first
`step_budget` steps are read; more steps are no failure. Each read step is the text between its
first and second `:`, through Python evaluation; any error in reading or applying a step fails
the whole answer. Each `(weight, lifters)` pair of a step is skipped (the box stays, its lifters
stay free) when no remaining box equals the weight (`==`, so `72.0` is the box of 72), when an
index is `>=` the number of lifters, when a lifter is already used by an earlier pair of the
step, or when the capacities sum below the weight; otherwise the box is lifted. Success: no box
remains. Cost: the number of the last step that lifted a box.

Deliberate differences, each failing or skipping what the released code would reward:
- `eval` is replaced by `ast.literal_eval`: a step written as an expression (`50 + 10`,
  `list(range(2))`) is unreadable here, so the answer fails.
- A pair with a negative index is skipped (the released code wraps it to a lifter from the end);
  an index below minus the number of lifters fails the answer, as there.
- A pair that lists one lifter twice is skipped (the released code counts its capacity twice).
"""

from __future__ import annotations

import ast
from typing import Any

from csp.published.paper import extracted, too_long
from csp.tasks.base import Verdict
from csp.tasks.boxlift.models import BoxLiftInstance


class _Unreadable(Exception):
    """A step the released code cannot read or apply (its bare `except` fails the answer)."""


def _lifts(lifters: list[int], remaining: list[Any], used: set[Any], weight: Any, indices: Any) -> bool:
    """Apply one pair as the released loop does; True when the box is lifted. Raises _Unreadable."""
    try:
        if weight not in remaining:
            return False
        if any(index >= len(lifters) for index in indices):
            return False
        if any(index in used for index in indices):
            return False
        group = list(indices)
        capacity = sum(lifters[i] for i in group)
        if any(i < 0 for i in group) or len(set(group)) != len(group):
            return False  # deliberate: a wrapped index or a lifter listed twice carries nothing
        if capacity < weight:
            return False
        remaining.remove(weight)
        used.update(group)
    except Exception as exc:  # the released code's bare `except` around the whole step
        raise _Unreadable(type(exc).__name__) from None
    return True


def check(instance: BoxLiftInstance, text: str) -> Verdict:
    """The released checker's verdict on a response."""
    if (long := too_long(text)) is not None:
        return long
    lifters = list(instance.lifters)
    remaining: list[Any] = list(instance.boxes)
    steps = extracted(text).split("Step")[1:]
    last_lift = 0
    skipped = 0
    for index in range(min(instance.step_budget, len(steps))):
        used: set[Any] = set()
        try:
            parts = steps[index].split(":")
            if len(parts) < 2:
                raise _Unreadable("no ':'")
            try:
                assignments = ast.literal_eval(parts[1].strip())
            except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError) as exc:
                raise _Unreadable(type(exc).__name__) from None
            try:
                pairs = [tuple(pair) for pair in assignments]
            except Exception as exc:
                raise _Unreadable(type(exc).__name__) from None
            for pair in pairs:
                if len(pair) != 2:
                    raise _Unreadable("not a (weight, lifters) pair")
                if _lifts(lifters, remaining, used, *pair):
                    last_lift = index + 1
                else:
                    skipped += 1
        except _Unreadable as exc:
            return Verdict.fail("malformed", f"step {index + 1} cannot be read ({exc}): Invalid format", index,
                                skipped=float(skipped))
    stats = {"steps": float(len(steps)), "budget": float(instance.step_budget), "skipped": float(skipped),
             "lifted_fraction": 1 - len(remaining) / len(instance.boxes)}
    if remaining:
        # The constructor, not Verdict.fail: computed metrics come as a mapping, not as named floats.
        return Verdict(valid=False, code="boxes_left",
                       message=f"{len(remaining)} boxes are never lifted: {sorted(remaining, reverse=True)}",
                       metrics=stats)
    return Verdict.ok(f"all boxes lifted in {last_lift} steps", cost=float(last_lift), **stats)
