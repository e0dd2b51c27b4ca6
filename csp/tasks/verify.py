"""Checking a task's frozen instances: every stored reference's plan, cost and proof, then a re-solve within a budget."""

from __future__ import annotations

import statistics
import time
from typing import Any

from pydantic import BaseModel

from csp.tasks import store
from csp.tasks.base import Instance, Scoring, Task, UnknownTask, get_task
from csp.tasks.freeze import Progress
from csp.tasks.store import SpecError

COST_TOLERANCE = 1e-6
PROVEN_REL = 1e-6


class VerifyReport(BaseModel):
    """What `verify` found for one task."""

    task: str
    instances: int = 0
    plans_valid: int = 0
    proven_stored: int = 0
    reproved: int = 0
    solve_seconds: list[float] = []
    problems: list[str] = []
    error: str | None = None

    @property
    def ok(self) -> bool:
        """Whether every stored reference checked out and no re-solve contradicted one."""
        return self.error is None and not self.problems

    def row(self) -> list[Any]:
        """The report as one table row, in the order of VERIFY_HEADERS."""
        times = self.solve_seconds
        median = statistics.median(times) if times else float("nan")
        return [self.task, self.instances, self.plans_valid, self.proven_stored, self.reproved,
                median, max(times) if times else float("nan")]


VERIFY_HEADERS = ["task", "instances", "stored plans valid", "proven (stored)", "re-proved now",
                  "median solve s", "max solve s"]


def check_reference(task: Task, instance: Instance) -> str | None:
    """Why the stored reference of `instance` is wrong (None when its plan and cost check out)."""
    ref = instance.reference
    if ref is None:
        return f"{instance.id}: no stored reference"
    for scoring in Scoring:
        verdict = task.check(instance, ref.answer, scoring)
        if not verdict.valid:
            return f"{instance.id}: stored plan invalid under {scoring.value} scoring: {verdict.code}: {verdict.message}"
        cost = verdict.metrics.get("cost")
        if cost is None or abs(cost - ref.cost) > COST_TOLERANCE:
            return f"{instance.id}: stored cost {ref.cost:g} but the plan costs {cost} under {scoring.value} scoring"
    if ref.lower_bound > ref.cost + COST_TOLERANCE:
        return f"{instance.id}: stored lower bound {ref.lower_bound:g} exceeds the stored cost {ref.cost:g}"
    # Continuous tasks prove to a relative 1e-6 (an exact arc is drawn as a polyline); discrete ones exactly.
    if ref.proven and abs(ref.lower_bound - ref.cost) > max(COST_TOLERANCE, PROVEN_REL * abs(ref.cost)):
        return f"{instance.id}: marked proven but lower bound {ref.lower_bound:g} != cost {ref.cost:g}"
    return None


def verify_task(task_name: str, budget_s: float | None = 2.0, progress: Progress | None = None) -> VerifyReport:
    """Check every stored reference of a task, then re-solve each instance within `budget_s`."""
    report = VerifyReport(task=task_name)
    try:
        task = get_task(task_name)
        instances = store.load_instances(task_name)
    except (SpecError, UnknownTask) as exc:
        report.error = _first_line(exc)
        return report
    report.instances = len(instances)
    for inst in instances:
        problem = check_reference(task, inst)
        if problem:
            report.problems.append(problem)
        else:
            report.plans_valid += 1
            report.proven_stored += bool(inst.reference and inst.reference.proven)
    for inst in (progress or (lambda listed, _desc: listed))(instances, f"verify {task_name}"):
        began = time.perf_counter()
        fresh = task.solve(inst, budget_s=budget_s)
        report.solve_seconds.append(time.perf_counter() - began)
        stored = inst.reference
        if fresh.proven:
            report.reproved += 1
        if stored is None:
            continue
        # A fresh plan cheaper than a stored bound, or two proofs that disagree, mean a solver bug.
        if fresh.cost < stored.lower_bound - COST_TOLERANCE:
            report.problems.append(f"{inst.id}: re-solved cost {fresh.cost:g} is below the stored lower bound "
                                   f"{stored.lower_bound:g}")
        elif stored.proven and fresh.proven and abs(fresh.cost - stored.cost) > COST_TOLERANCE:
            report.problems.append(f"{inst.id}: stored optimum {stored.cost:g} but re-proved {fresh.cost:g}")
    return report


def _first_line(value: object) -> str:
    """The first line of an error's text, for one-line reports."""
    text = str(value).strip()
    return text.splitlines()[0] if text else type(value).__name__
