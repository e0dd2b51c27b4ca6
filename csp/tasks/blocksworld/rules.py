"""Blocksworld's rules: blocks and stacks in canonical spelling, one move's legality, and the strict verdict."""

from __future__ import annotations

from csp.tasks.base import IllegalAction, Verdict
from csp.tasks.blocksworld.models import BlockMove, BlocksworldInstance, BlocksworldPlan, Stacks
from csp.tasks.parsing import canonical_text, read_int


def canonical_block(token: str) -> str:
    """A block name as the rules compare it: NFKC-normalised, upper case."""
    text = canonical_text(token).strip()
    # Only ASCII is upper-cased: `str.upper` maps other letters onto block names (dotless `ı` -> `I`).
    return text.upper() if text.isascii() else text


def canonical_stack(token: str) -> str:
    """A stack token as the rules compare it: its number without prefix or padding (`stack 02` -> `2`),
    or the token itself when it is no stack number (the validator reports it)."""
    body = canonical_text(token).strip().lower().removeprefix("stack").strip()
    return str(read_int(body)) if body.isascii() and body.isdigit() else token


def stack_index(token: str, n_stacks: int) -> int | None:
    """0-based stack index of a stack token such as `2` or `stack2`, or None if not a stack."""
    body = canonical_stack(token)
    if not (body.isascii() and body.isdigit()):
        return None
    k = int(body)
    return k - 1 if 1 <= k <= n_stacks else None


def move_text(block: str, src: int | str, dst: int | str) -> str:
    """One answer line."""
    return f"Move {block} from {src} to {dst}"


def apply_move(state: Stacks, move: BlockMove, blocks: set[str]) -> Stacks:
    """The state after one move; raises IllegalAction with the rule it breaks."""
    n = len(state)
    if move.block not in blocks:
        raise IllegalAction("unknown_block", f"block {move.block!r} is not in this world")
    src, dst = stack_index(move.source, n), stack_index(move.dest, n)
    for token, index in ((move.source, src), (move.dest, dst)):
        if index is None:
            raise IllegalAction("unknown_stack", f"{token!r} is not a stack (stacks are 1..{n})")
    assert src is not None and dst is not None
    if src == dst:
        raise IllegalAction("same_stack", f"source and destination are both stack{src + 1}")
    stack = state[src]
    if move.block not in stack:
        where = next(k + 1 for k, s in enumerate(state) if move.block in s)
        raise IllegalAction("wrong_source", f"block {move.block} is on stack{where}, not stack{src + 1}")
    if stack[-1] != move.block:
        raise IllegalAction("not_top_block", f"block {move.block} is under {stack[-1]} on stack{src + 1}")
    new = list(state)
    new[src] = stack[:-1]
    new[dst] = state[dst] + (move.block,)
    return tuple(new)


def validate_strict(instance: BlocksworldInstance, plan: BlocksworldPlan) -> Verdict:
    """The strict verdict: the moves played from the initial stacks, the first broken rule failing the plan."""
    # Canonical values on both sides: block letters upper-cased, stack tokens as their numbers.
    state: Stacks = tuple(tuple(canonical_block(b) for b in s) for s in instance.initial)
    blocks = {canonical_block(b) for b in instance.blocks()}
    for step, move in enumerate(plan.moves):
        move = BlockMove(block=canonical_block(move.block), source=canonical_stack(move.source),
                         dest=canonical_stack(move.dest))
        try:
            state = apply_move(state, move, blocks)
        except IllegalAction as err:
            return Verdict.fail(err.code, f"move {step + 1} ({move_text(move.block, move.source, move.dest)}): "
                                f"{err.message}", step=step)
    goal = tuple(tuple(canonical_block(b) for b in s) for s in instance.goal_stacks())
    for k, (have, want) in enumerate(zip(state, goal, strict=True)):
        if have != want:
            return Verdict.fail(
                "goal_not_reached",
                f"after {len(plan.moves)} moves stack{k + 1} is {' '.join(have) or '(empty)'}, "
                f"the goal is {' '.join(want) or '(empty)'}",
                step=len(plan.moves) - 1 if plan.moves else None,
            )
    return Verdict.ok(f"goal reached in {len(plan.moves)} moves", cost=float(len(plan.moves)))
