"""Canonical mutations of a valid BoxNet v2 answer, one broken rule each (see `csp.tasks.mutation`)."""

from __future__ import annotations

from csp.tasks.boxnet_v2.task import BoxnetV2Instance, BoxnetV2Plan, cell_name, parse_cell
from csp.tasks.mutation import Mutation

State = list[tuple[str, str]]


def canonical_mutations(instance: BoxnetV2Instance, plan: BoxnetV2Plan) -> list[Mutation]:
    """The first state broken in each way the rules name, a box that jumps, the initial state skipped
    and the last state dropped (a plan with no state to spare, such as a reference, then misses the goal)."""
    from csp.tasks.base import get_task  # the registry imports this family, so it is reached late

    task = get_task(instance.task)

    def answer(states: list[State]) -> str:
        return task.format_answer(instance, BoxnetV2Plan(states=states))

    if not plan.states or not plan.states[0]:
        return []
    first, rest = plan.states[0], plan.states[1:]
    (box, cell), others = first[0], first[1:]
    out = [
        Mutation(what="the first state names a box twice", code="duplicate_box", step=0,
                 answer=answer([[(box, cell), *first], *rest])),
        Mutation(what="the first state leaves a box out", code="wrong_boxes", step=0, answer=answer([others, *rest])),
        Mutation(what="the first state puts a box off the grid", code="unknown_cell", step=0,
                 answer=answer([[(box, f"C{instance.rows + 1},1"), *others], *rest])),
    ]
    if len(plan.states) < 2:
        return out
    out += [
        Mutation(what="the initial state is skipped", code="not_initial", step=0, answer=answer(rest)),
        Mutation(what="the last state is dropped", code="not_goal", step=len(plan.states) - 2,
                 answer=answer(plan.states[:-1])),
    ]
    # The first box of the instance jumps two or more cells between the first two states.
    mover = next(iter(instance.initial))
    here = parse_cell(instance.initial[mover], instance.rows, instance.cols)
    assert here is not None  # the instance validates its cells
    far = next(((r, c) for r in range(instance.rows) for c in range(instance.cols)
                if abs(r - here[0]) + abs(c - here[1]) >= 2), None)
    if far is not None:
        jumped = [(b, cell_name(far) if b == mover else c) for b, c in plan.states[1]]
        out.append(Mutation(what="a box jumps two cells at once", code="not_adjacent", step=1,
                            answer=answer([first, jumped, *plan.states[2:]])))
    return out
