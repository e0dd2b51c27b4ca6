"""Canonical mutations of a valid BoxNet3D answer, one broken rule each (see `csp.tasks.mutation`)."""

from __future__ import annotations

from csp.tasks.boxnet3d.models import Boxnet3dInstance, Boxnet3dPlan, PickPlace
from csp.tasks.mutation import Mutation


def canonical_mutations(instance: Boxnet3dInstance, plan: Boxnet3dPlan) -> list[Mutation]:
    """The first action broken in each way the rules name, the last action repeated (its box is then
    already in its bowl) and the last action dropped (a plan with no action to spare, such as a
    reference, then leaves a box out of its bowl)."""
    from csp.tasks.base import get_task  # the registry imports this family, so it is reached late

    task = get_task(instance.task)

    def answer(actions: list[PickPlace]) -> str:
        return task.format_answer(instance, Boxnet3dPlan(actions=actions))

    if not plan.actions:
        return []
    first, rest, last = plan.actions[0], plan.actions[1:], plan.actions[-1]
    region = next((z for z, spec in instance.zones.items() if spec.kind == "region"), None)
    out = [
        Mutation(what="the first action names an arm the instance lacks", code="unknown_arm", step=0,
                 answer=answer([first.model_copy(update={"arm": "no_such_arm"}), *rest])),
        Mutation(what="the first action names a box the instance lacks", code="unknown_box", step=0, robot=first.arm,
                 answer=answer([first.model_copy(update={"box": "no_such_box"}), *rest])),
        Mutation(what="the first action places its box nowhere", code="unknown_destination", step=0,
                 robot=first.arm, answer=answer([first.model_copy(update={"destination": "nowhere"}), *rest])),
        Mutation(what="the last action is repeated", code="box_already_in_bowl", step=len(plan.actions),
                 robot=last.arm, answer=answer([*plan.actions, last])),
        Mutation(what="the last action is dropped", code="goal_not_reached", answer=answer(plan.actions[:-1])),
    ]
    if region is not None:
        out.append(Mutation(what="the first action places its box on a workspace region", code="not_a_destination",
                            step=0, robot=first.arm,
                            answer=answer([first.model_copy(update={"destination": region}), *rest])))
    return out
