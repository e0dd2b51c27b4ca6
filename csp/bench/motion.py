"""Motion-task figures: solve-and-validate every frozen instance, validation time of the stored
references, and the visibility-graph planner against OMPL (time and path length) on a sample.

`python -m csp.bench motion [--sample K] [--ompl BITstar] [--budget 1.0] [--skip-verify]`
"""

from __future__ import annotations

import argparse
import statistics
import time

from csp.tasks.base import get_task, task_names
from csp.tasks.store import SpecError, load_instances

MOTION_TASKS = ("path_racecars", "path_drones", "shape_formation")
PATH_TASKS = ("path_racecars", "path_drones")


def _registered(names) -> list[str]:
    known = set(task_names())
    return [n for n in names if n in known]


def verify(names: list[str]) -> None:
    """Solve and validate every frozen instance; then time validating the stored references."""
    total_solve, total_check, total = 0.0, 0.0, 0
    for name in names:
        task = get_task(name)
        try:
            instances = load_instances(name)
        except SpecError as exc:
            print(f"{name}: skipped ({exc})")
            continue
        started = time.perf_counter()
        bad = [i.id for i in instances if not task.check(i, task.solve(i).answer).valid]
        solve_s = time.perf_counter() - started
        started = time.perf_counter()
        stored_bad = [i.id for i in instances if not task.check(i, i.reference.answer).valid]
        check_s = time.perf_counter() - started
        total_solve, total_check, total = total_solve + solve_s, total_check + check_s, total + len(instances)
        print(f"{name}: solved+validated {len(instances) - len(bad)}/{len(instances)} in {solve_s:.1f} s; "
              f"stored references valid {len(instances) - len(stored_bad)}/{len(instances)}, validated in "
              f"{check_s:.2f} s")
    print(f"all motion tasks: {total} instances solved+validated in {total_solve:.1f} s; stored references "
          f"validated in {total_check:.2f} s")


def compare(names: list[str], sample: int, planner: str, budget: float) -> None:
    """Visibility-graph vs OMPL: whole-instance solve times and per-robot path length ratios."""
    from csp.geometry import path_length
    from csp.solvers.motion_ompl import ompl_path
    from csp.solvers.motion_visibility import VisibilityPlanner
    from csp.tasks._motion import problem_of

    print(f"\nvisibility graph vs OMPL {planner} ({budget:g} s per robot), {sample} instances per tier")
    print("| task | VG full schedule median / max (s) | OMPL paths, all robots, median / max (s) "
          "| OMPL / VG path length per robot, median / max | OMPL failures |")
    print("|---|---|---|---|---|")
    for name in names:
        task = get_task(name)
        instances = [i for i in load_instances(name) if int(i.id.split("_")[1]) < sample]
        vg_times, ompl_times, ratios, failures = [], [], [], 0
        for inst in instances:
            started = time.perf_counter()
            task.solve(inst)
            vg_times.append(time.perf_counter() - started)
            problem = problem_of(inst)
            vis = VisibilityPlanner(problem)
            started = time.perf_counter()
            for robot in problem.robots:
                length, path = vis.shortest_path(robot)
                other = ompl_path(problem, robot, path[-1], planner, budget)
                if other is None:
                    failures += 1
                else:
                    ratios.append(path_length(other) / length if length > 0 else 1.0)
            ompl_times.append(time.perf_counter() - started)
        print(f"| {name} | {statistics.median(vg_times):.3f} / {max(vg_times):.3f} | "
              f"{statistics.median(ompl_times):.3f} / {max(ompl_times):.3f} | "
              f"{statistics.median(ratios):.4f} / {max(ratios):.4f} | {failures} |")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.bench motion", description=__doc__.splitlines()[0])
    parser.add_argument("--sample", type=int, default=1, help="instances per tier for the OMPL comparison")
    parser.add_argument("--ompl", default="BITstar", help="OMPL planner name (RRTstar, BITstar, PRMstar, ...)")
    parser.add_argument("--budget", type=float, default=1.0, help="OMPL seconds per robot")
    parser.add_argument("--skip-verify", action="store_true")
    args = parser.parse_args(argv)
    if not args.skip_verify:
        verify(_registered(MOTION_TASKS))
    compare(_registered(PATH_TASKS), args.sample, args.ompl, args.budget)
    return 0
