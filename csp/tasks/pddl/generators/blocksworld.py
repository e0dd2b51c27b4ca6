"""Blocksworld in PDDL from the native Blocksworld instances: the same stacks, the same moves."""

from __future__ import annotations

from csp.tasks.blocksworld.task import BlocksworldInstance
from csp.tasks.pddl.generators.text import problem_text
from csp.tasks.pddl.models import GroundAction


def base(k: int) -> str:
    """The bottom of stack k (1-based)."""
    return f"s{k}"


def from_native(native: BlocksworldInstance) -> str:
    """The problem of a native instance: blocks on bases `s1..sN`, goal stacks exact, other stacks empty."""
    blocks = [b.lower() for b in native.blocks()]
    init: list[tuple[str, ...]] = []
    for k, stack in enumerate(native.initial, 1):
        below = base(k)
        for b in stack:
            init.append(("on", b.lower(), below))
            below = b.lower()
        init.append(("clear", below))
    goal: list[tuple[str, ...]] = []
    for k, tower in enumerate(native.goal_stacks(), 1):
        below = base(k)
        for b in tower:
            goal.append(("on", b.lower(), below))
            below = b.lower()
        if not tower:
            goal.append(("clear", below))
    bases = [base(k) for k in range(1, native.n_stacks + 1)]
    return problem_text("blocksworld", "blocksworld-stacks", {"block": blocks, "base": bases}, init, goal)


def pddl_steps(native: BlocksworldInstance, moves: list[tuple[str, int, int]]) -> list[GroundAction]:
    """Native moves `(block, source stack, destination stack)` as PDDL moves, read in the native state:
    `(move x <object under x> <top of D, or sD>)` when x is the top of stack S, else `(move x <top of S>
    ...)`, which no state allows, so a move is legal in PDDL exactly when it is legal natively. The
    steps stop after the first illegal move (both validators stop there)."""
    stacks = [[b.lower() for b in s] for s in native.initial]

    def top(k: int) -> str:
        return stacks[k - 1][-1] if 1 <= k <= len(stacks) and stacks[k - 1] else base(k)

    out: list[GroundAction] = []
    for block, src, dst in moves:
        x = block.lower()
        source = stacks[src - 1] if 1 <= src <= len(stacks) else []
        on_top = bool(source) and source[-1] == x
        below = (source[-2] if len(source) > 1 else base(src)) if on_top else top(src)
        out.append(GroundAction(name="move", args=(x, below, top(dst))))
        if not (on_top and 1 <= dst <= len(stacks) and dst != src):
            break
        stacks[dst - 1].append(source.pop())
    return out
