"""Blocksworld in PDDL: the domain of `pddl_blocksworld` (fixed stacks, bases `s1..sN`, no table), each
instance's problem (goal stacks exact, other stacks empty), and plans carried across in both directions.

Faithful: `pddl_blocksworld` is built from these native problems, and a move is legal in PDDL exactly when
the native move is (`steps`); each action is one move."""

from __future__ import annotations

from csp.tasks.blocksworld.models import BlocksworldInstance, BlocksworldPlan
from csp.tasks.offers import EncodingError, PddlAtom, PddlProblem
from csp.tasks.store import tasks_root

NativeMove = tuple[str, int, int]  # (block, source stack, destination stack), stacks 1-based


def base(k: int) -> str:
    """The bottom of stack k (1-based)."""
    return f"s{k}"


def native_moves(plan: BlocksworldPlan) -> list[NativeMove]:
    """A plan's moves with their stack numbers as integers (a plan of canonical stack tokens)."""
    return [(m.block, int(m.source), int(m.dest)) for m in plan.moves]


class BlocksworldEncoding:
    """The encoding of the module docstring."""

    def domain(self) -> str:
        return (tasks_root() / "pddl_blocksworld" / "domain.pddl").read_text()

    def problem(self, instance: BlocksworldInstance) -> PddlProblem:
        """Blocks on bases `s1..sN`, goal stacks exact, other stacks empty."""
        blocks = [b.lower() for b in instance.blocks()]
        init: list[PddlAtom] = []
        for k, stack in enumerate(instance.initial, 1):
            below = base(k)
            for b in stack:
                init.append(("on", b.lower(), below))
                below = b.lower()
            init.append(("clear", below))
        goal: list[PddlAtom] = []
        for k, tower in enumerate(instance.goal_stacks(), 1):
            below = base(k)
            for b in tower:
                goal.append(("on", b.lower(), below))
                below = b.lower()
            if not tower:
                goal.append(("clear", below))
        bases = [base(k) for k in range(1, instance.n_stacks + 1)]
        return PddlProblem(name="blocksworld", domain="blocksworld-stacks", objects={"block": blocks, "base": bases},
                           init=init, goal=goal)

    def answer(self, instance: BlocksworldInstance, plan: list[PddlAtom]) -> str:
        """A plan's moves read back in the native state as `Move X from S to D` lines."""
        stacks = [[b.lower() for b in s] for s in instance.initial]

        def stack_of(name: str) -> int:
            if name.startswith("s") and name[1:].isdigit() and 1 <= int(name[1:]) <= len(stacks):
                return int(name[1:])
            found = [k for k, s in enumerate(stacks, 1) if name in s]
            if not found:
                raise EncodingError(f"{name} is neither a block nor a base of this instance")
            return found[0]

        lines = []
        for action in plan:
            if action[0] != "move" or len(action) != 4:
                raise EncodingError(f"({' '.join(action)}) is not a move of the blocksworld domain")
            block, _below, dest = action[1:]
            src, dst = stack_of(block), stack_of(dest)
            lines.append(f"Move {block.upper()} from {src} to {dst}")
            if stacks[src - 1] and stacks[src - 1][-1] == block and src != dst:
                stacks[dst - 1].append(stacks[src - 1].pop())
        return "<<<\n" + "\n".join(lines) + "\n>>>"

    def steps(self, instance: BlocksworldInstance, plan: BlocksworldPlan) -> list[PddlAtom]:
        """The plan's moves (canonical stack numbers) as PDDL moves (`pddl_steps`)."""
        return pddl_steps(instance, native_moves(plan))


def pddl_steps(native: BlocksworldInstance, moves: list[NativeMove]) -> list[PddlAtom]:
    """Native moves as PDDL moves, read in the native state: `(move x <object under x> <top of D, or sD>)`
    when x is the top of stack S, else `(move x <top of S> ...)`, which no state allows, so a move is legal
    in PDDL exactly when it is legal natively. The steps stop after the first illegal move (both
    validators stop there)."""
    stacks = [[b.lower() for b in s] for s in native.initial]

    def top(k: int) -> str:
        return stacks[k - 1][-1] if 1 <= k <= len(stacks) and stacks[k - 1] else base(k)

    out: list[PddlAtom] = []
    for block, src, dst in moves:
        x = block.lower()
        source = stacks[src - 1] if 1 <= src <= len(stacks) else []
        on_top = bool(source) and source[-1] == x
        below = (source[-2] if len(source) > 1 else base(src)) if on_top else top(src)
        out.append(("move", x, below, top(dst)))
        if not (on_top and 1 <= dst <= len(stacks) and dst != src):
            break
        stacks[dst - 1].append(source.pop())
    return out


ENCODING = BlocksworldEncoding()
