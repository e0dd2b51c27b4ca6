"""Canonical mutations of a valid Shape Formation answer, one broken rule each (see `csp.tasks.mutation`)."""

from __future__ import annotations

from csp.tasks.mutation import Mutation
from csp.tasks.shape_formation.models import Move, ShapeFormationInstance, ShapeFormationPlan


def canonical_mutations(instance: ShapeFormationInstance, plan: ShapeFormationPlan) -> list[Mutation]:
    """The first move broken in each way the rules name, a box moved again at the end, and the last
    move dropped (a plan with no move to spare, such as a reference, then leaves a box off its shape)."""
    from csp.tasks.base import get_task  # the registry imports this family, so it is reached late

    task = get_task(instance.task)

    def answer(moves: list[Move]) -> str:
        return task.format_answer(instance, ShapeFormationPlan(moves=moves))

    if not plan.moves:
        return []
    first, rest = plan.moves[0], plan.moves[1:]
    x0, y0, x1, y1 = instance.table
    away = (x1 + (x1 - x0), y1 + (y1 - y0))  # a table's width beyond its corner: near no grid point
    return [
        Mutation(what="the first move names a box the instance lacks", code="unknown_box", step=0,
                 answer=answer([first.model_copy(update={"box": "no_such_box"}), *rest])),
        Mutation(what="the first move places its box far from its shape", code="off_grid", step=0,
                 answer=answer([first.model_copy(update={"place": away}), *rest])),
        Mutation(what="the first move is repeated at the end", code="box_moved_twice", step=len(plan.moves),
                 answer=answer([*plan.moves, first])),
        Mutation(what="the last move is dropped", code="off_shape", answer=answer(plan.moves[:-1])),
    ]
