"""`python -m csp.bench tasks`: time `verify` over the discrete tasks and the validation of every stored plan.

The discrete tasks are the paper's tasks with a released checker (their `offers.paper_reading`): blocksworld,
boxlift, boxnet, boxnet_v2 and gridworld. Goals on a 2-core machine: verify of these five at the
default budget under 120 s in total; validating all stored reference plans (700 for five tasks) under 2 s.
"""

from __future__ import annotations

import argparse
import time

from csp.tasks import store
from csp.tasks.base import Scoring, get_task, task_names
from csp.tasks.verify import VERIFY_HEADERS, VerifyReport, verify_task

VERIFY_GOAL_S, VALIDATE_GOAL_S = 120.0, 2.0


def discrete_tasks() -> list[str]:
    """The registered tasks the paper evaluates with a released checker (the goals are set for them)."""
    return [name for name in task_names() if get_task(name).offers.paper_reading is not None]


def print_reports(reports: list[VerifyReport]) -> None:
    """One line per task in the verify table's columns, then each problem found."""
    print(" | ".join(VERIFY_HEADERS))
    for report in reports:
        print(" | ".join(f"{value:.2f}" if isinstance(value, float) else str(value) for value in report.row()))
    for report in reports:
        for problem in ([report.error] if report.error else []) + report.problems:
            print(f"{report.task}: {problem}")


def time_validation(names: list[str]) -> tuple[int, float, float]:
    """(plans, seconds to load the instance files, seconds to parse and validate every stored plan)."""
    began = time.perf_counter()
    loaded = []
    for name in names:
        try:
            loaded.append((get_task(name), store.load_instances(name)))
        except store.SpecError:
            continue  # reported by verify already
    load_s = time.perf_counter() - began
    plans = [(task, inst, inst.reference.answer) for task, instances in loaded for inst in instances
             if inst.reference is not None]
    began = time.perf_counter()
    for task, inst, answer in plans:
        task.check(inst, answer, Scoring.STRICT)
    return len(plans), load_s, time.perf_counter() - began


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.bench tasks", description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="+", default=None, help="tasks to time (default: the discrete ones registered)")
    parser.add_argument("--budget", type=float, default=2.0, help="re-solve budget per instance, seconds (default 2)")
    args = parser.parse_args(argv)
    registered = task_names()
    names = args.tasks or discrete_tasks()
    missing = [n for n in names if n not in registered]
    if missing:
        print(f"not registered, skipped: {', '.join(missing)}")
        names = [n for n in names if n in registered]

    began = time.perf_counter()
    reports = []
    for name in names:
        t0 = time.perf_counter()
        reports.append(verify_task(name, args.budget))
        print(f"verify {name}: {time.perf_counter() - t0:.1f} s", flush=True)
    verify_s = time.perf_counter() - began
    print_reports(reports)
    print(f"verify total: {verify_s:.1f} s for {sum(r.instances for r in reports)} instances "
          f"(goal < {VERIFY_GOAL_S:.0f} s) - {'met' if verify_s < VERIFY_GOAL_S else 'MISSED'}")

    plans, load_s, validate_s = time_validation(names)
    per_ms = 1000 * validate_s / plans if plans else float("nan")
    print(f"validate stored plans: {plans} plans in {validate_s:.3f} s ({per_ms:.2f} ms each; instance files "
          f"loaded in {load_s:.2f} s) (goal < {VALIDATE_GOAL_S:.0f} s) - "
          f"{'met' if validate_s < VALIDATE_GOAL_S else 'MISSED'}")
    return 0 if all(r.ok for r in reports) else 1
