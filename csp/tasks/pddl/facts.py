"""A PDDL plan as facts for an instance page: the initial state split by whether any action can change a
fact, then each step's added and deleted facts."""

from __future__ import annotations

from csp.tasks.facts import FactChanges, StepChange
from csp.tasks.pddl.drawing import fact_steps
from csp.tasks.pddl.family import PddlInstance, PddlTask
from csp.tasks.pddl.prompt import fact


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
