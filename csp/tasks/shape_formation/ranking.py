"""Shape Formation's ranking hint for step-wise candidates: the reference's order of boxes and their places."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from csp.tasks.contract import FollowReference, RankingHint, ReferenceOrder
from csp.tasks.models import Action, Instance, ParseError

if TYPE_CHECKING:  # the task module imports this one
    from csp.tasks.shape_formation.task import ShapeFormation


def reference_order(task: ShapeFormation, instance: Instance) -> RankingHint:
    """The library's places are not the reference's, so the reference gives the order of the boxes and the
    place each aims for; with no reference move to go by, the default hint (which then looks one step ahead)."""
    plan = task.parse(instance.reference.answer) if instance.reference is not None else None
    if plan is None or isinstance(plan, ParseError) or not plan.moves:
        return FollowReference()
    order = {move.box: k for k, move in enumerate(plan.moves)}
    place = {move.box: move.place for move in plan.moves}

    def position(action: Action) -> tuple[int, float] | None:
        """The reference's place in its order of the box `action` moves, and how far from its place it lands."""
        box = action.data["box"]
        if box not in order:
            return None
        return order[box], math.dist(action.data["place"], place[box])

    return ReferenceOrder(position=position)
