"""Canonical mutations of a valid BoxLift answer, one broken rule each (see `csp.tasks.mutation`)."""

from __future__ import annotations

from csp.tasks.boxlift.models import Assignment, BoxLiftInstance, BoxLiftPlan, LiftStep
from csp.tasks.mutation import Mutation


def canonical_mutations(instance: BoxLiftInstance, plan: BoxLiftPlan) -> list[Mutation]:
    """The first assignment broken in each way the rules name, a step past the end (over the budget
    when the plan uses it all, else lifting a box already lifted) and the last step dropped (a plan
    with no step to spare, such as a reference, then leaves boxes)."""
    from csp.tasks.base import get_task  # the registry imports this family, so it is reached late

    task = get_task(instance.task)

    def answer(steps: list[LiftStep]) -> str:
        return task.format_answer(instance, BoxLiftPlan(steps=steps))

    def with_first(assignment: Assignment) -> str:
        return answer([LiftStep(assignments=[assignment, *first_step[1:]]), *plan.steps[1:]])

    if not plan.steps or not plan.steps[0].assignments:
        return []
    first_step = plan.steps[0].assignments
    first = first_step[0]
    out = [
        Mutation(what="the first assignment lifts a weight no box has", code="unknown_weight", step=0,
                 answer=with_first(Assignment(weight=max(instance.boxes) + 1, lifters=first.lifters))),
        Mutation(what="the first assignment names a lifter past the last", code="bad_lifter_index", step=0,
                 answer=with_first(Assignment(weight=first.weight, lifters=[*first.lifters, len(instance.lifters)]))),
        Mutation(what="the last step is dropped", code="boxes_left", answer=answer(plan.steps[:-1])),
    ]
    if first.lifters:
        out.append(Mutation(what="the first assignment lists a lifter twice", code="lifter_reused", step=0,
                            answer=with_first(Assignment(weight=first.weight, lifters=[*first.lifters, first.lifters[0]]))))
    weakest = min(range(len(instance.lifters)), key=lambda j: instance.lifters[j])
    if instance.lifters[weakest] < first.weight:
        out.append(Mutation(what="the weakest lifter alone lifts the first box", code="over_capacity", step=0,
                            answer=with_first(Assignment(weight=first.weight, lifters=[weakest]))))
    extra = LiftStep(assignments=[Assignment(weight=first.weight, lifters=[weakest])])
    late = len(plan.steps)
    code = "over_budget" if late >= instance.step_budget else "box_not_remaining"
    out.append(Mutation(what="a step after the last lifts the first box again", code=code, step=late,
                        answer=answer([*plan.steps, extra])))
    return out
