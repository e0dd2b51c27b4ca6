"""`python -m csp.bench boxlift`: instances proven optimal within a per-instance budget, and how far
the published greedy step budget is from the optimum."""

from __future__ import annotations

import argparse
import json
import statistics
from collections import Counter
from pathlib import Path

from csp.tasks.boxlift.cpsat import solve_boxlift
from csp.tasks.boxlift.models import BoxLiftInstance
from csp.tasks.store import SpecError, instances_of


def _published(root: Path) -> list[tuple[str, list[int], list[int]]]:
    """The paper's BoxLift files (`BoxLift_<boxes>_<lifters>/BoxLift<k>/BoxLift.json`) under `root`."""
    out = []
    for path in sorted(root.glob("BoxLift_*/BoxLift*/BoxLift.json")):
        data = json.loads(path.read_text())
        out.append((f"{path.parent.parent.name}/{path.parent.name}", data["boxes"], data["lifters"]))
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.bench boxlift", description=__doc__)
    parser.add_argument("--budget", type=float, default=10.0, help="seconds per instance (default 10)")
    parser.add_argument("--published", type=Path, help="a BoxLift_dataset folder to run instead of tasks/")
    parser.add_argument("--limit", type=int, help="only the first N instances")
    args = parser.parse_args(argv)
    try:
        if args.published:
            items = _published(args.published)
            if not items:
                raise SpecError(f"no BoxLift_*/BoxLift*/BoxLift.json files under {args.published}")
        else:
            items = [(i.id, i.boxes, i.lifters) for i in instances_of(BoxLiftInstance, "boxlift")]
    except SpecError as exc:
        print(f"error: {exc}")
        return 2
    items = items[: args.limit] if args.limit else items

    proven, seconds, gaps, open_ids = 0, [], Counter[int](), []
    for name, boxes, lifters in items:
        r = solve_boxlift(boxes, lifters, args.budget, workers=1)
        seconds.append(r.seconds)
        if r.proven:
            proven += 1
            gaps[r.greedy_budget - r.steps] += 1
        else:
            open_ids.append(f"{name} ({r.lower_bound}..{r.steps})")
    n = len(items)
    print(f"BoxLift reference solver, 1 worker, {args.budget:g} s per instance, {n} instances")
    print(f"proven optimal: {proven}/{n}")
    print(f"solve seconds: median {statistics.median(seconds):.2f}, max {max(seconds):.2f}, total {sum(seconds):.1f}")
    print("greedy budget minus optimum (proven instances):")
    for gap in sorted(gaps):
        print(f"  {gap:+d} steps: {gaps[gap]}")
    print(f"greedy budget optimal: {gaps[0]}/{proven}")
    if open_ids:
        print("not proven (lower..upper):", ", ".join(open_ids))
    return 0
