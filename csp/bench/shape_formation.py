"""Shape Formation figures: reference solve time over the 140 frozen instances and validation time."""

from __future__ import annotations

import statistics
import time

from csp.tasks.base import Scoring, get_task
from csp.tasks.store import load_instances


def main(argv: list[str]) -> int:
    task = get_task("shape_formation")
    instances = load_instances("shape_formation")
    solve, gaps = [], []
    for inst in instances:
        began = time.perf_counter()
        ref = task.solve(inst)
        solve.append(time.perf_counter() - began)
        gaps.append(ref.cost / ref.lower_bound if ref.lower_bound > 0 else 1.0)
    plans = [task.parse(inst.reference.answer) for inst in instances]
    began = time.perf_counter()
    valid = sum(task.validate(inst, plan, Scoring.STRICT).valid for inst, plan in zip(instances, plans, strict=True))
    check = time.perf_counter() - began
    print(f"solve: {len(instances)} instances, median {statistics.median(solve) * 1000:.1f} ms, "
          f"max {max(solve) * 1000:.1f} ms, total {sum(solve):.2f} s")
    print(f"cost / lower bound: median {statistics.median(gaps):.3f}, max {max(gaps):.3f}")
    print(f"validate {len(plans)} reference plans: {check * 1000:.1f} ms ({valid} valid)")
    return 0
