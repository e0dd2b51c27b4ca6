"""Reading answer text into ground actions: one `(action obj1 obj2 ...)` per line.

Canonical reading, before any rule: the `<<<...>>>` span (csp.tasks.parsing), NFKC form, lower
case (PDDL names are case-insensitive), markdown marks (`*`, a backtick) dropped, runs of
whitespace read as one space, a list marker (`-`, `1.`, `Step 1:`) and a trailing `.`, `,` or `;`
ignored. A line without parentheses is prose and skipped; a line with parentheses that is not
exactly one flat action is `malformed`.
"""

from __future__ import annotations

import re

from pydantic import ConfigDict

from csp.tasks.base import ParseError, Plan
from csp.tasks.parsing import canonical_text, extract_answer
from csp.tasks.pddl.models import GroundAction

_LINE = re.compile(r"^(?:[-•]\s*|\d+\s*[:.)]\s*|step\s*\d+\s*[:.)-]?\s*)?\(\s*([^()]+?)\s*\)\s*[.,;]?$")
_DECORATION = re.compile(r"[*`]")


class PddlPlan(Plan):
    """The ground actions of an answer, in order."""

    model_config = ConfigDict(extra="forbid")

    steps: list[GroundAction]



def read_action(line: str) -> GroundAction | None:
    """One answer line as a ground action in canonical form, or None if it is not one."""
    text = " ".join(_DECORATION.sub("", canonical_text(line)).lower().split())
    found = _LINE.match(text)
    if found is None:
        return None
    name, *args = found.group(1).split()
    return GroundAction(name=name, args=tuple(args))


def parse_plan(text: str) -> PddlPlan | ParseError:
    """The plan of an answer text (see the module docstring); never raises."""
    try:
        body = extract_answer(text)
    except ValueError as exc:
        return ParseError(message=str(exc).splitlines()[0])
    steps: list[GroundAction] = []
    for raw in body.splitlines():
        if "(" not in raw and ")" not in raw:
            continue
        action = read_action(raw)
        if action is None:
            return ParseError(message=f"not one action of the form (action obj1 obj2 ...): {raw.strip()[:80]!r}")
        steps.append(action)
    if not steps:
        return ParseError(message="no actions found; expected one (action obj1 obj2 ...) per line")
    return PddlPlan(steps=steps)


def plan_text(steps: list[GroundAction]) -> str:
    """Answer text for ground actions, one per line."""
    return "\n".join(a.text() for a in steps)
