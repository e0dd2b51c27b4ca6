"""Drawing a PDDL plan: the true facts before the plan and after each step, as text or HTML."""

from __future__ import annotations

from html import escape

from csp.tasks.base import ParseError
from csp.tasks.pddl.family import PddlInstance, PddlTask
from csp.tasks.pddl.grounding import Illegal, apply
from csp.tasks.pddl.prompt import fact


def fact_steps(task: PddlTask, instance: PddlInstance, answer: str | None) -> list[tuple[str, list[str], str]]:
    """(step heading, true facts, what changed) for the initial state and each legal step; a last
    entry names the first illegal step, if any."""
    domain, problem = task.model(instance)
    state = frozenset(problem.init)
    out = [("initial state", [fact(a) for a in sorted(state)], "")]
    plan = task.parse(answer) if answer else None
    if plan is None or isinstance(plan, ParseError):
        return out
    for k, action in enumerate(plan.steps, 1):
        try:
            after = apply(domain, problem, state, action)
        except Illegal as err:
            out.append((f"step {k} {action.text()}: illegal ({err.code})", [], err.message))
            break
        change = [f"+{fact(a)}" for a in sorted(after - state)] + [f"-{fact(a)}" for a in sorted(state - after)]
        out.append((f"after step {k} {action.text()}", [fact(a) for a in sorted(after)], " ".join(change)))
        state = after
    return out


def facts_html(task: PddlTask, instance: PddlInstance, answer: str | None) -> str:
    """The fact lists as an HTML table, one row per step."""
    rows = "".join(f"<tr><td>{escape(head)}</td><td>{escape(change)}</td><td>{escape(', '.join(facts))}</td></tr>"
                   for head, facts, change in fact_steps(task, instance, answer))
    return f"<table class=\"facts\"><tr><th>step</th><th>changed</th><th>true facts</th></tr>{rows}</table>"
