"""Blocksworld in PDDL: the domain of `pddl_blocksworld` (fixed stacks, bases `s1..sN`), the problem of
csp.tasks.pddl.generators.blocksworld, a plan's moves read back in the native state as `Move X from S to D`.

Faithful: the PDDL family is built from these native instances and its moves are legal exactly when the
native moves are (csp.tasks.pddl.generators.blocksworld.pddl_steps); each action is one move."""

from __future__ import annotations

from csp.tasks.blocksworld.task import BlocksworldInstance
from csp.tasks.pddl.encoding import EncodingError, PddlEncoding
from csp.tasks.pddl.family import domain_file
from csp.tasks.pddl.generators.blocksworld import from_native
from csp.tasks.pddl.models import GroundAction


class BlocksworldEncoding(PddlEncoding):
    """The encoding of the module docstring."""

    def domain(self) -> str:
        return domain_file("pddl_blocksworld").read_text()

    def problem(self, instance: BlocksworldInstance) -> str:
        return from_native(instance)

    def answer(self, instance: BlocksworldInstance, plan: list[GroundAction]) -> str:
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
            if action.name != "move" or len(action.args) != 3:
                raise EncodingError(f"{action.text()} is not a move of the blocksworld domain")
            block, _below, dest = action.args
            src, dst = stack_of(block), stack_of(dest)
            lines.append(f"Move {block.upper()} from {src} to {dst}")
            if stacks[src - 1] and stacks[src - 1][-1] == block and src != dst:
                stacks[dst - 1].append(stacks[src - 1].pop())
        return "<<<\n" + "\n".join(lines) + "\n>>>"


ENCODING = BlocksworldEncoding()
