"""`python -m csp.tasks.pddl.crosscheck FAMILY...`: the own validator against unified-planning's on
every stored reference and on mutated plans; prints agreement counts and exits 1 on any disagreement."""

from __future__ import annotations

import random
import sys

from pydantic import BaseModel, Field

from csp.tasks.base import get_task
from csp.tasks.pddl.family import PddlTask
from csp.tasks.pddl.models import GroundAction
from csp.tasks.pddl.mutations import KINDS, mutate
from csp.tasks.pddl.up_check import up_valid
from csp.tasks.pddl.validator import validate
from csp.tasks.store import load_instances


class Agreement(BaseModel):
    """Counts of one family's cross-check."""

    family: str
    references: int = 0
    references_agree: int = 0
    mutated: int = 0
    mutated_agree: int = 0
    mutated_invalid: int = 0
    disagreements: list[str] = Field(default_factory=list)

    def line(self) -> str:
        return (f"{self.family}: references {self.references_agree}/{self.references} valid in both; mutated plans "
                f"{self.mutated_agree}/{self.mutated} agree ({self.mutated_invalid} invalid)")


def crosscheck(task: PddlTask, mutations_per_kind: int = 1, seed: int = 0, limit: int | None = None) -> Agreement:
    """Both validators on each instance's reference and its mutations."""
    report = Agreement(family=task.name)
    rng = random.Random(seed)
    for inst in load_instances(task.name)[:limit]:
        domain, problem = task.model(inst)
        assert inst.reference is not None
        plan = task.parse(inst.reference.answer)
        steps: list[GroundAction] = plan.steps  # type: ignore[union-attr]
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


def main(argv: list[str]) -> int:
    ok = True
    for name in argv:
        task = get_task(name)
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
