"""The released BoxNet-v2 checker (run_Boxnet_v2_RoboSteer_test.py: check_llm_response), re-stated.

Reading: the extraction of `csp.published.paper` (the last span's content); from it, the first
`<<<...>>>` match if there is one, through `json.loads`; failing that `json.loads` of the text
itself; failing that the GPT-4o re-extraction (here the text itself again) and its first span.
So Python-literal quotes and fences fail, and a repeated key keeps its last value. Rules: a list
of at least two states, each an object with exactly the instance's boxes as keys; the first
state equal to the initial state and the last to the goal state (cell names exactly as
written); between consecutive states a box either stays or moves to a cell of the published
adjacency table of its cell, a box marked `"goal"` stays marked and is marked only at its goal
cell, and at most one box leaves any cell. Cost: the number of states.
The released code raises on a JSON number, `true`/`false` or `null` as the whole plan (it prints
its length); such answers fail here as `published_crash`. (An unhashable cell would raise too,
but only as the cell a box leaves, and no legal transition can enter one.)
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any

from csp.published.paper import crash, extracted, first_span, reextract, too_long
from csp.tasks.base import Verdict
from csp.tasks.gridworld.paper import adjacency

if TYPE_CHECKING:
    from csp.tasks.boxnet_v2.task import BoxnetV2Instance


def _load(response: str) -> Any:
    """The plan as check_llm_response loads it; raises ValueError when every attempt fails."""
    for text in (response, None, reextract(response)):
        try:
            if text is None:
                return json.loads(response)
            body = first_span(text)
            if body is None:
                raise ValueError("no markers")
            return json.loads(body)
        except Exception:  # each attempt of the released code is wrapped in `except Exception`
            continue
    raise ValueError("could not extract a JSON-formatted plan")


def _legal(plan: list[dict[str, Any]], instance: BoxnetV2Instance) -> Verdict | None:
    """check_plan_legality: the fault of the first illegal transition, if any."""
    table = adjacency(instance.rows, instance.cols)
    for i in range(len(plan) - 1):
        before, after = plan[i], plan[i + 1]
        leaving: dict[Any, int] = {}
        for box in instance.initial:
            here, there = before.get(box), after.get(box)
            if here == "goal" and there != "goal":
                return Verdict.fail("goal_left", f"state {i + 1}: {box} was marked 'goal' and changed", i + 1)
            if here != there:
                leaving[here] = leaving.get(here, 0) + 1
                if there == "goal":
                    if here != instance.goal[box]:
                        return Verdict.fail("not_at_goal", f"state {i + 1}: {box} marked 'goal' away from its goal", i + 1)
                elif here not in table:
                    return Verdict.fail("unknown_cell", f"state {i}: {box} is at {here!r}, not a cell", i)
                elif there not in table.get(here, []):
                    return Verdict.fail("not_adjacent", f"state {i + 1}: {box} moves from {here} to {there!r}, "
                                        "not adjacent", i + 1)
        for cell, count in leaving.items():
            if count > 1:
                return Verdict.fail("cell_conflict", f"state {i + 1}: more than one box leaves {cell}", i + 1)
    return None


def check(instance: BoxnetV2Instance, text: str) -> Verdict:
    """The released checker's verdict on a response."""
    if (long := too_long(text)) is not None:
        return long
    try:
        plan = _load(extracted(text))
    except ValueError as exc:
        return Verdict.fail("malformed", str(exc))
    if plan is None or isinstance(plan, int | float):
        return crash(f"len() of a JSON {type(plan).__name__}")  # the script prints len(plan) first
    if not isinstance(plan, list):
        return Verdict.fail("malformed", "the extracted JSON is not a list of states")
    if len(plan) < 2:
        return Verdict.fail("empty_plan", f"the plan should have at least 2 states, got {len(plan)}")
    for i, state in enumerate(plan):
        if not isinstance(state, dict):
            return Verdict.fail("malformed", f"state {i} is not an object", i)
        if set(state) != set(instance.initial):
            return Verdict.fail("wrong_boxes", f"state {i} does not name exactly the boxes", i)
    if plan[0] != dict(instance.initial):
        return Verdict.fail("not_initial", "the first state is not the initial state", 0)
    if plan[-1] != dict(instance.goal):
        return Verdict.fail("not_goal", "the last state is not the goal state", len(plan) - 1)
    fault = _legal(plan, instance)
    return fault or Verdict.ok(f"all boxes at their goals in {len(plan)} states", cost=float(len(plan)))
