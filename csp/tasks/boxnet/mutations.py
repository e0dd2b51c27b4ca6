"""Canonical mutations of a valid BoxNet answer, one broken rule each (see `csp.tasks.mutation`)."""

from __future__ import annotations

import re

from csp.tasks.boxnet.models import BoxnetInstance, BoxnetPlan
from csp.tasks.mutation import Mutation

_MOVED_BOX = re.compile(r"move\(\s*box_(\w+)\s*,")


def canonical_mutations(instance: BoxnetInstance, plan: BoxnetPlan) -> list[Mutation]:
    """The first action of the first step broken in each way the rules name, and the last step
    dropped (a plan with no step to spare, such as a reference, then leaves boxes out)."""
    from csp.tasks.base import get_task  # the registry imports this family, so it is reached late

    task = get_task(instance.task)

    def answer(steps: list[list[tuple[str, str]]]) -> str:
        return task.format_answer(instance, BoxnetPlan(steps=steps))

    if not plan.steps or not plan.steps[0]:
        return []
    (agent, action), others = plan.steps[0][0], plan.steps[0][1:]
    rest = plan.steps[1:]
    moved = _MOVED_BOX.match(action)
    out = [
        Mutation(what="the first key is not an agent", code="bad_agent", step=0,
                 answer=answer([[(agent.replace("Agent", "Robot"), action), *others], *rest])),
        Mutation(what="the first agent acts twice in the first step", code="duplicate_agent", step=0, robot=agent,
                 answer=answer([[(agent, action), (agent, action), *others], *rest])),
        Mutation(what="the first action moves a box the instance lacks", code="unknown_box", step=0, robot=agent,
                 answer=answer([[(agent, "move(box_nosuchcolour, target_nosuchcolour)"), *others], *rest])),
        Mutation(what="the last step is dropped", code="boxes_left", answer=answer(plan.steps[:-1])),
    ]
    if moved is not None:
        colour = moved[1]
        far = f"square[{instance.rows + instance.cols + 0.5}, 0.5]"
        out += [
            Mutation(what="the first action moves its box off the grid", code="destination_off_grid", step=0,
                     robot=agent, answer=answer([[(agent, f"move(box_{colour}, {far})"), *others], *rest])),
            Mutation(what="the first action puts its box into a target of no colour of the instance",
                     code="wrong_target", step=0, robot=agent,
                     answer=answer([[(agent, f"move(box_{colour}, target_nosuchcolour)"), *others], *rest])),
        ]
    return out
