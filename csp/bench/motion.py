"""Motion-task figures: solve-and-validate every frozen instance, validation time of the stored
references, and the exact tangent-graph planner against OMPL (time and path length) on every path
instance (or a sample per tier).

`python -m csp.bench motion [--sample K] [--ompl BITstar] [--budget 1.0] [--skip-verify]`
"""

from __future__ import annotations

import argparse
import statistics
import time

from csp.tasks.base import get_task, task_names
from csp.tasks.store import SpecError, instances_of, load_instances


def motion_tasks() -> list[str]:
    """The tasks whose plans are timed motions (their class says so)."""
    return [name for name in task_names() if get_task(name).motion]


def path_tasks() -> list[str]:
    """The motion tasks of robots moving among obstacles (the shared MotionTask), which OMPL can plan too."""
    from csp.tasks.motion_task import MotionTask

    return [name for name in motion_tasks() if isinstance(get_task(name), MotionTask)]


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
        stored_bad = [i.id for i in instances if i.reference is None or not task.check(i, i.reference.answer).valid]
        check_s = time.perf_counter() - started
        total_solve, total_check, total = total_solve + solve_s, total_check + check_s, total + len(instances)
        print(f"{name}: solved+validated {len(instances) - len(bad)}/{len(instances)} in {solve_s:.1f} s; "
              f"stored references valid {len(instances) - len(stored_bad)}/{len(instances)}, validated in "
              f"{check_s:.2f} s")
    print(f"all motion tasks: {total} instances solved+validated in {total_solve:.1f} s; stored references "
          f"validated in {total_check:.2f} s")


def compare(names: list[str], sample: int | None, planner: str, budget: float) -> None:
    """Exact tangent-graph paths and the full reference schedule against OMPL paths to the same goal
    points: time per instance and path length per robot."""
    from csp.geometry import path_length
    from csp.motion.exact import ExactPlanner
    from csp.motion.ompl_planner import ompl_path
    from csp.tasks.motion_rules import GEOM_TOL, MotionInstance, motion_problem

    scope = "every instance" if sample is None else f"{sample} instances per tier"
    print(f"\nexact tangent graph vs OMPL {planner} ({budget:g} s per robot), {scope}")
    print("| task | instances | exact paths, all robots, median / max (s) | reference schedule median / max (s) "
          "| OMPL paths, all robots, median / max (s) | OMPL / exact length per robot, median / min "
          "| exact longer than OMPL | OMPL failures |")
    print("|---|---|---|---|---|---|---|---|")
    for name in names:
        task = get_task(name)
        instances = [i for i in instances_of(MotionInstance, name) if sample is None or int(i.id.split("_")[1]) < sample]
        exact_times, ref_times, ompl_times, ratios, longer, failures = [], [], [], [], 0, 0
        for inst in instances:
            problem = motion_problem(inst)
            started = time.perf_counter()
            exact = ExactPlanner(problem, GEOM_TOL)
            paths = {r.name: exact.reachable_path(r) for r in problem.robots}
            exact_times.append(time.perf_counter() - started)
            started = time.perf_counter()
            task.solve(inst)
            ref_times.append(time.perf_counter() - started)
            started = time.perf_counter()
            for robot in problem.robots:
                path = paths[robot.name]
                goal = path.pieces[-1].b if path.pieces else robot.start
                other = ompl_path(problem, robot, goal, planner, budget)
                if other is None:
                    failures += 1
                    continue
                ratio = path_length(other) / path.length if path.length > 0 else 1.0
                ratios.append(ratio)
                longer += path.length > path_length(other) + 1e-9
            ompl_times.append(time.perf_counter() - started)
        if not instances:
            continue
        print(f"| {name} | {len(instances)} | {statistics.median(exact_times):.4f} / {max(exact_times):.4f} | "
              f"{statistics.median(ref_times):.3f} / {max(ref_times):.3f} | "
              f"{statistics.median(ompl_times):.3f} / {max(ompl_times):.3f} | "
              f"{statistics.median(ratios):.4f} / {min(ratios):.4f} | {longer} | {failures} |")
        print(f"{name}: OMPL / exact paths time at the median: "
              f"{statistics.median(ompl_times) / statistics.median(exact_times):.0f}x; "
              f"OMPL / full reference schedule: {statistics.median(ompl_times) / statistics.median(ref_times):.1f}x")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.bench motion", description=__doc__.splitlines()[0])
    parser.add_argument("--sample", type=int, default=None,
                        help="instances per tier for the OMPL comparison (default: every instance)")
    parser.add_argument("--ompl", default="BITstar", help="OMPL planner name (RRTstar, BITstar, PRMstar, ...)")
    parser.add_argument("--budget", type=float, default=1.0, help="OMPL seconds per robot")
    parser.add_argument("--skip-verify", action="store_true")
    args = parser.parse_args(argv)
    if not args.skip_verify:
        verify(motion_tasks())
    compare(path_tasks(), args.sample, args.ompl, args.budget)
    return 0
