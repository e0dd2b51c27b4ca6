"""Shape Formation figures: per tier, proofs, cost over bound, the time limit over the reference, and
solve and validation times over the 140 frozen instances."""

from __future__ import annotations

import statistics
import time

from csp.tasks.base import Reference, Scoring, get_task
from csp.tasks.shape_formation.models import ShapeFormationInstance
from csp.tasks.shape_formation.solver import forget_solves, solve_reference
from csp.tasks.store import instances_of


def _solve_fresh(inst: ShapeFormationInstance) -> float:
    """Wall seconds of one reference solve, not served from the generator's cache."""
    forget_solves()
    began = time.perf_counter()
    solve_reference(inst)
    return time.perf_counter() - began


def _reference(inst: ShapeFormationInstance) -> Reference:
    if inst.reference is None:
        raise ValueError(f"{inst.id} has no stored reference; freeze the instances first")
    return inst.reference


def main(argv: list[str]) -> int:
    task = get_task("shape_formation")
    instances = instances_of(ShapeFormationInstance, "shape_formation")
    references = [_reference(inst) for inst in instances]
    plans = [task.parse(ref.answer) for ref in references]
    began = time.perf_counter()
    valid = sum(task.validate(inst, plan, Scoring.STRICT).valid for inst, plan in zip(instances, plans, strict=True))
    check = time.perf_counter() - began
    print("tier  n   proven  cost/bound median  max     T/reference min  max    solve s median  max")
    total = 0.0
    for tier in sorted({i.tier for i in instances}):
        group = [i for i in instances if i.tier == tier]
        gaps = [_reference(i).cost / _reference(i).lower_bound for i in group]
        slack = [i.t_max / _reference(i).cost for i in group]
        times = [_solve_fresh(i) for i in group]
        total += sum(times)
        print(f"{tier:<5} {len(group):<3} {sum(_reference(i).proven for i in group):<7} {statistics.median(gaps):<18.4f} "
              f"{max(gaps):<7.4f} {min(slack):<16.3f} {max(slack):<6.3f} {statistics.median(times):<15.2f} "
              f"{max(times):.2f}")
    print(f"solve all {len(instances)}: {total:.1f} s; validate {len(plans)} reference plans: {check * 1000:.1f} ms "
          f"({valid} valid)")
    return 0
