"""Canonical mutations of a valid Blocksworld answer, one broken rule each (see `csp.tasks.mutation`)."""

from __future__ import annotations

import string

from csp.tasks.blocksworld.models import BlockMove, BlocksworldInstance, BlocksworldPlan
from csp.tasks.blocksworld.rules import stack_index
from csp.tasks.mutation import Mutation


def canonical_mutations(instance: BlocksworldInstance, plan: BlocksworldPlan) -> list[Mutation]:
    """The first move broken in each way the rules name, and the last move dropped (a plan with no
    move to spare, such as a reference, then misses the goal)."""
    from csp.tasks.base import get_task  # the registry imports this family, so it is reached late

    task = get_task(instance.task)

    def answer(moves: list[BlockMove]) -> str:
        return task.format_answer(instance, BlocksworldPlan(moves=moves))

    if not plan.moves:
        return []
    first, rest = plan.moves[0], plan.moves[1:]
    n = instance.n_stacks
    blocks = {b for s in instance.initial for b in s}
    out = [
        Mutation(what="the first move names a block the world lacks", code="unknown_block", step=0,
                 answer=answer([first.model_copy(update={"block": next(c for c in string.ascii_uppercase
                                                                       if c not in blocks)}), *rest])),
        Mutation(what="the first move goes to a stack past the last", code="unknown_stack", step=0,
                 answer=answer([first.model_copy(update={"dest": str(n + 1)}), *rest])),
        Mutation(what="the first move puts its block back on its own stack", code="same_stack", step=0,
                 answer=answer([first.model_copy(update={"dest": first.source}), *rest])),
        Mutation(what="the last move is dropped", code="goal_not_reached",
                 step=len(plan.moves) - 2 if len(plan.moves) > 1 else None, answer=answer(plan.moves[:-1])),
    ]
    # A third stack, neither the block's nor the destination, so the move is no same-stack move either.
    taken = {next(k for k, s in enumerate(instance.initial) if first.block in s), stack_index(first.dest, n)}
    elsewhere = next((k for k in range(n) if k not in taken), None)
    if elsewhere is not None:
        out.append(Mutation(what="the first move takes its block from a stack it is not on", code="wrong_source",
                            step=0, answer=answer([first.model_copy(update={"source": str(elsewhere + 1)}), *rest])))
    tall = next((k for k, s in enumerate(instance.initial) if len(s) >= 2), None)
    if tall is not None:
        under = BlockMove(block=instance.initial[tall][0], source=str(tall + 1),
                          dest=str(next(k for k in range(n) if k != tall) + 1))
        out.append(Mutation(what="a block under another moves first", code="not_top_block", step=0,
                            answer=answer([under, *rest])))
    return out
