"""Blocksworld in PDDL from the native Blocksworld instances: the same stacks, the same moves."""

from __future__ import annotations

from csp.tasks.blocksworld import BlocksworldInstance
from csp.tasks.pddl.generators.text import problem_text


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
    for k, stack in enumerate(native.goal_stacks(), 1):
        below = base(k)
        for b in stack:
            goal.append(("on", b.lower(), below))
            below = b.lower()
        if not stack:
            goal.append(("clear", below))
    bases = [base(k) for k in range(1, native.n_stacks + 1)]
    return problem_text("blocksworld", "blocksworld-stacks", {"block": blocks, "base": bases}, init, goal)


def native_move(step_args: tuple[str, ...], state_stacks: list[list[str]]) -> tuple[str, int, int]:
    """A PDDL `(move b from to)` as the native move (block, source stack, destination stack), 1-based."""
    block, _from, to = step_args
    src = next(k for k, s in enumerate(state_stacks, 1) if block.upper() in s)
    dst = int(to[1:]) if to.startswith("s") and to[1:].isdigit() else next(
        k for k, s in enumerate(state_stacks, 1) if to.upper() in s)
    return block.upper(), src, dst
