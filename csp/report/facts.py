"""A PDDL plan on an instance page: the facts no action changes once, the others at the start, then what
each step added and deleted (rather than every true fact at every step)."""

from __future__ import annotations

from html import escape

from pydantic import BaseModel

from csp.tasks.pddl.drawing import fact_steps
from csp.tasks.pddl.family import PddlInstance, PddlTask
from csp.tasks.pddl.prompt import fact


class StepChange(BaseModel):
    """One step of the plan: its heading, the facts it made true and false, or why it was illegal."""

    heading: str
    added: list[str]
    deleted: list[str]
    note: str = ""


class FactChanges(BaseModel):
    """The plan's facts as a reader wants them: static ones once, the initial others, then the changes."""

    static: list[str]
    initial: list[str]
    steps: list[StepChange]


def fact_changes(task: PddlTask, instance: PddlInstance, answer: str | None) -> FactChanges:
    """The facts of the initial state split by whether any action of the domain can change them, and each
    step's added and deleted facts."""
    domain, problem = task.model(instance)
    changeable = {lit.predicate for schema in domain.schemas for lit in (*schema.add, *schema.delete)}
    static = [fact(a) for a in sorted(problem.init) if a[0] not in changeable]
    initial = [fact(a) for a in sorted(problem.init) if a[0] in changeable]
    [(_, start, _), *after] = fact_steps(task, instance, answer)
    steps: list[StepChange] = []
    before = set(start)
    for heading, facts, change in after:
        if not facts:  # the first illegal step: the state is not advanced, the message says why
            steps.append(StepChange(heading=heading, added=[], deleted=[], note=change))
            break
        now = set(facts)
        steps.append(StepChange(heading=heading, added=sorted(now - before), deleted=sorted(before - now)))
        before = now
    return FactChanges(static=static, initial=initial, steps=steps)


def _facts(items: list[str]) -> str:
    return "<br>".join(escape(item) for item in items) if items else "-"


def fact_changes_html(changes: FactChanges) -> str:
    """The static and initial facts as two lists, then one left-aligned row per step: added, deleted."""
    rows = "".join(f"<tr><td>{escape(step.heading)}</td><td class=\"added\">{_facts(step.added)}</td>"
                   f"<td class=\"deleted\">{_facts(step.deleted)}</td>"
                   f"<td>{escape(step.note)}</td></tr>" for step in changes.steps)
    table = ("<table class=\"facts\"><thead><tr><th>step</th><th>added</th><th>deleted</th><th>note</th></tr>"
             f"</thead><tbody>{rows}</tbody></table>") if changes.steps else "<p>No plan steps to show.</p>"
    return (f"<p><b>Static facts</b> (no action changes them; {len(changes.static)}): "
            f"{escape(', '.join(changes.static)) or '-'}</p>"
            f"<p><b>Initial state</b> (the others; {len(changes.initial)}): "
            f"{escape(', '.join(changes.initial)) or '-'}</p>{table}")
