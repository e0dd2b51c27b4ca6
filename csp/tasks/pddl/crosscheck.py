"""`python -m csp.tasks.pddl.crosscheck [--native-blocksworld] FAMILY...`: the own validator against
unified-planning's on every stored reference and on mutated plans (with `--native-blocksworld` also
against the native Blocksworld validator); prints agreement counts, exits 1 on any disagreement."""

from __future__ import annotations

import argparse
import random
import sys
from collections.abc import Sequence
from typing import Protocol, runtime_checkable

from pydantic import BaseModel, Field

from csp.tasks.base import ParseError, Reference, UnknownTask, get_task
from csp.tasks.pddl.answer import PddlPlan
from csp.tasks.pddl.encoding import encoding_of
from csp.tasks.pddl.family import PddlInstance, PddlTask
from csp.tasks.pddl.models import GroundAction
from csp.tasks.pddl.mutations import KINDS, mutate
from csp.tasks.pddl.reader import read_up
from csp.tasks.pddl.up_check import up_valid
from csp.tasks.pddl.validator import validate
from csp.tasks.store import find_instance_of, instances_of


class Agreement(BaseModel):
    """Counts of one family's cross-check."""

    family: str
    readings: int = 0
    readings_agree: int = 0
    references: int = 0
    references_agree: int = 0
    mutated: int = 0
    mutated_agree: int = 0
    mutated_invalid: int = 0
    disagreements: list[str] = Field(default_factory=list)

    def line(self) -> str:
        return (f"{self.family}: problem readings {self.readings_agree}/{self.readings} equal; "
                f"references {self.references_agree}/{self.references} valid in both; mutated plans "
                f"{self.mutated_agree}/{self.mutated} agree ({self.mutated_invalid} invalid)")


def crosscheck(task: PddlTask, mutations_per_kind: int = 1, seed: int = 0, limit: int | None = None) -> Agreement:
    """Both validators on each instance's reference and its mutations."""
    report = Agreement(family=task.name)
    rng = random.Random(seed)
    for inst in instances_of(PddlInstance, task.name)[:limit]:
        domain, problem = task.model(inst)
        report.readings += 1
        if read_up(task.domain_text, inst.problem)[1] == problem:
            report.readings_agree += 1
        else:
            report.disagreements.append(f"{inst.id}: the fast problem reading differs from unified-planning's")
        assert inst.reference is not None
        plan = task.parse(inst.reference.answer)
        assert isinstance(plan, PddlPlan), plan  # a stored reference always parses
        steps: list[GroundAction] = plan.steps
        mine, theirs = validate(domain, problem, steps).valid, up_valid(task.domain_text, inst.problem, steps)
        report.references += 1
        report.references_agree += mine and theirs
        if not (mine and theirs):
            report.disagreements.append(f"{inst.id}: reference own={mine} up={theirs}")
        for kind in KINDS:
            for _ in range(mutations_per_kind):
                mutated = mutate(domain, problem, steps, kind, rng)
                mine = validate(domain, problem, mutated).valid
                theirs = up_valid(task.domain_text, inst.problem, mutated)
                report.mutated += 1
                report.mutated_agree += mine == theirs
                report.mutated_invalid += not mine
                if mine != theirs:
                    report.disagreements.append(f"{inst.id} {kind}: own={mine} up={theirs}")
    return report


@runtime_checkable
class _Move(Protocol):
    """One move of a native Blocksworld plan, as the cross-check reads it."""

    block: str
    source: str
    dest: str


@runtime_checkable
class _NativePlan(Protocol):
    """A native Blocksworld plan, as the cross-check reads it (the family is reached through the registry)."""

    @property
    def moves(self) -> Sequence[_Move]: ...


@runtime_checkable
class _NativeInstance(Protocol):
    """A native Blocksworld instance, as the cross-check reads it."""

    reference: Reference | None

    def blocks(self) -> list[str]: ...

    def goal_stacks(self) -> tuple[tuple[str, ...], ...]: ...


def crosscheck_native_blocksworld(mutations: int = 12, limit: int | None = None) -> Agreement:
    """Native Blocksworld's validator, the own PDDL validator and unified-planning's on each native
    reference and its mutations (native moves carried across step by step by the family's PDDL encoding)."""
    from csp.tasks.pddl.mutations import mutate_native_moves

    native_task, task = get_task("blocksworld"), get_task("pddl_blocksworld")
    encoding = encoding_of(native_task)
    assert isinstance(task, PddlTask) and encoding is not None
    report = Agreement(family="pddl_blocksworld vs native blocksworld")
    for inst in instances_of(PddlInstance, task.name)[:limit]:
        native = find_instance_of(native_task.instance_model, native_task.name, inst.id)
        assert isinstance(native, _NativeInstance) and native.reference is not None
        domain, problem = task.model(inst)
        native_plan = native_task.parse(native.reference.answer)
        assert isinstance(native_plan, _NativePlan), native_plan  # a stored reference always parses
        moves = [(m.block, int(m.source), int(m.dest)) for m in native_plan.moves]
        rng = random.Random(inst.id)
        goal = [list(s) for s in native.goal_stacks()]
        plans = [moves] + [mutate_native_moves(moves, native.blocks(), goal, rng) for _ in range(mutations)]
        for k, plan in enumerate(plans):
            answer = "\n".join(f"Move {b} from {s} to {d}" for b, s, d in plan)
            truth = native_task.check(native, answer).valid
            parsed = native_task.parse(answer)
            # A mutation may drop a plan's only move: no moves, no steps.
            steps = [] if isinstance(parsed, ParseError) else encoding.steps(native, parsed)
            mine, theirs = validate(domain, problem, steps).valid, up_valid(task.domain_text, inst.problem, steps)
            agree = truth == mine == theirs
            if k == 0:
                report.references += 1
                report.references_agree += agree and truth
            else:
                report.mutated += 1
                report.mutated_agree += agree
                report.mutated_invalid += not truth
            if not agree:
                report.disagreements.append(f"{inst.id} plan {k}: native={truth} own={mine} up={theirs}")
    return report


def main(argv: list[str]) -> int:
    """Cross-check the named PDDL families (and, with --native-blocksworld, native Blocksworld); exit 1 on any disagreement."""
    parser = argparse.ArgumentParser(prog="python -m csp.tasks.pddl.crosscheck", description="The own PDDL validator against unified-planning's on every stored reference and on mutated plans.")
    parser.add_argument("families", nargs="*", help="PDDL families to cross-check (e.g. pddl_gripper)")
    parser.add_argument("--native-blocksworld", action="store_true",
                        help="also compare native Blocksworld's validator with both PDDL validators")
    args = parser.parse_args(argv)
    ok = True
    if args.native_blocksworld:
        report = crosscheck_native_blocksworld()
        print(report.line(), flush=True)
        for line in report.disagreements[:10]:
            print(f"  {line}")
        ok &= not report.disagreements
    for name in args.families:
        try:
            task = get_task(name)
        except UnknownTask as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        if not isinstance(task, PddlTask):
            print(f"error: {name} is not a PDDL family", file=sys.stderr)
            return 2
        report = crosscheck(task)
        print(report.line(), flush=True)
        for line in report.disagreements[:10]:
            print(f"  {line}")
        ok &= not report.disagreements
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
