"""The released Gridworld checker (run_Gridworld_RoboSteer_test.py: check_llm_response), re-stated.

Reading: `ast.literal_eval` of the whole response; if that raises ValueError or SyntaxError, the
*first* `<<<...>>>` match (stripped; `[]` when there is none) through `ast.literal_eval`. The
value must be a list of strings. Rules, on the cell names exactly as written: the first cell is
the start; each next cell is in the published adjacency table of the previous one (4-neighbours
named `C{r},{c}`, no self-loops); no next cell is an obstacle; every goal appears. So a cell
spelt in any other way (`C02,3`, `C2, 3`, full-width digits) is not adjacent to anything. The
GPT-4o re-extraction in the script only feeds a log file, never the verdict.
Other exceptions of `literal_eval` (TypeError for `{[1]: 2}`, MemoryError, RecursionError) stop
the released script; they fail here as `published_crash`.
"""

from __future__ import annotations

import ast
from typing import TYPE_CHECKING, Any

from csp.published.paper import crash, first_span, too_long
from csp.tasks.base import Verdict

if TYPE_CHECKING:
    from csp.tasks.gridworld.task import GridworldInstance


def adjacency(rows: int, cols: int) -> dict[str, list[str]]:
    """The published adjacency table: cell name -> names of its 4-neighbours."""
    table: dict[str, list[str]] = {}
    for r in range(1, rows + 1):
        for c in range(1, cols + 1):
            near = [(r, c - 1), (r, c + 1), (r - 1, c), (r + 1, c)]
            table[f"C{r},{c}"] = [f"C{a},{b}" for a, b in near if 1 <= a <= rows and 1 <= b <= cols]
    return table


def read_plan(text: str) -> Any:
    """The plan as the released script reads it; raises ValueError with the failure, or lets a crash through."""
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        body = first_span(text)
        try:
            return ast.literal_eval("[]" if body is None else body)
        except (ValueError, SyntaxError):
            raise ValueError("the extracted content is not a Python literal") from None


def check(instance: GridworldInstance, text: str) -> Verdict:
    """The released checker's verdict on a response."""
    if (long := too_long(text)) is not None:
        return long
    try:
        plan = read_plan(text)
    except ValueError as exc:
        return Verdict.fail("malformed", str(exc))
    except (TypeError, MemoryError, RecursionError) as exc:
        return crash(type(exc).__name__)
    if not isinstance(plan, list):
        return Verdict.fail("wrong_type", "the extracted value is not a list")
    if any(not isinstance(cell, str) for cell in plan):
        return Verdict.fail("wrong_type", "some entries of the list are not strings")
    if not plan:
        return Verdict.fail("empty_plan", "empty plan")
    if plan[0] != instance.start:
        return Verdict.fail("wrong_start", f"the plan does not start at {instance.start}", 0)
    table = adjacency(instance.rows, instance.cols)
    obstacles = set(instance.obstacles)
    for i in range(1, len(plan)):
        if plan[i] not in table[plan[i - 1]]:
            return Verdict.fail("not_adjacent", f"move {i}: {plan[i]!r} is not adjacent to {plan[i - 1]}", i)
        if plan[i] in obstacles:
            return Verdict.fail("obstacle", f"move {i} enters the obstacle {plan[i]}", i)
    missed = [g for g in instance.goals if g not in set(plan)]
    if missed:
        return Verdict.fail("goals_missed", f"goals never visited: {', '.join(missed)}", len(plan) - 1)
    return Verdict.ok(cost=float(len(plan) - 1))
