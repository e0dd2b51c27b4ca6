"""Reference plans from Fast Downward (through up-fast-downward).

A* with LM-cut inside the budget proves its plan optimal (LM-cut is admissible). Otherwise
LAMA's first plan is stored, unproven, with an admissible bound: the largest f-value A* reached
(every open node's f is at most the optimum while the optimal path is open), at least LM-cut's
value at the initial state.
"""

from __future__ import annotations

import functools
import os
import re
import time
from typing import Any

from pydantic import BaseModel

from csp.tasks.base import Reference
from csp.tasks.pddl.models import GroundAction
from csp.tasks.pddl.reader import up_problem
from csp.tasks.pddl.up_text import csp_name

_F_LAYER = re.compile(r"\bf = (\d+)")
_INITIAL_H = re.compile(r"Initial heuristic value for lmcut: (\d+)")
DEFAULT_BUDGET_S = 2.0


class NoPlan(RuntimeError):
    """Fast Downward returned no plan: `Unsolvable` when it proved there is none, `OutOfBudget` otherwise."""


class Unsolvable(NoPlan):
    """The search space was exhausted: no plan exists."""


class OutOfBudget(NoPlan):
    """No plan within the time budget: a larger budget may find one."""


class FdRun(BaseModel):
    """One Fast Downward run: its plan (if any), whether it finished, whether it proved that no plan
    exists, and the bound its log shows."""

    steps: list[GroundAction] | None
    finished: bool
    unsolvable: bool = False
    bound: int
    seconds: float


@functools.cache
def _planner_class() -> Any:
    """up-fast-downward's planner, with the translator's output kept in the solve's own folder."""
    from up_fast_downward import FastDownwardPDDLPlanner

    class PrivateSasPlanner(FastDownwardPDDLPlanner):
        """Fast Downward's driver writes `output.sas` in the working directory unless told where: two solves
        sharing a directory (threads of one run, test workers, a multirun's jobs) then read each other's
        translation, and a plan comes back in another problem's names ("The name down does not correspond to
        any item"). The file goes beside the plan file, in this solve's own temporary folder."""

        def _base_cmd(self, plan_filename: str) -> list[str]:
            sas_file = os.path.join(os.path.dirname(plan_filename), "output.sas")
            return [*super()._base_cmd(plan_filename), "--sas-file", sas_file]

    return PrivateSasPlanner


def _run(domain_text: str, problem_text: str, *, search: str | None, alias: str | None, budget_s: float) -> FdRun:
    from unified_planning.shortcuts import get_environment

    get_environment().credits_stream = None
    problem = up_problem(domain_text, problem_text)
    start = time.perf_counter()
    with _planner_class()(fast_downward_search_time_limit=f"{max(1, round(budget_s))}s",
                          fast_downward_search_config=search or None, fast_downward_alias=alias or None) as planner:
        result = planner.solve(problem)
    seconds = time.perf_counter() - start
    log = "\n".join(m.message for m in result.log_messages or [])
    bound = max([0, *map(int, _F_LAYER.findall(log)), *map(int, _INITIAL_H.findall(log))])
    steps = None
    if result.plan is not None:
        steps = [GroundAction(name=a.action.name.lower(), args=tuple(csp_name(str(p)) for p in a.actual_parameters))
                 for a in result.plan.actions]
    finished = result.status.name in {"SOLVED_SATISFICING", "SOLVED_OPTIMALLY"} and "Solution found" in log
    return FdRun(steps=steps, finished=finished, unsolvable=result.status.name == "UNSOLVABLE_PROVEN", bound=bound,
                 seconds=seconds)


def solve(domain_text: str, problem_text: str, budget_s: float | None = None,
          fallback: tuple[str, float] | None = None) -> tuple[Reference, list[GroundAction]]:
    """The reference of a problem and its plan; Unsolvable or OutOfBudget when no planner finds a plan.

    `fallback` is a second optimal search (an A* configuration and its budget) tried when LM-cut
    does not finish in time, for families whose spec asks every instance to be proven."""
    from csp.tasks.pddl.answer import plan_text

    budget = DEFAULT_BUDGET_S if budget_s is None else budget_s
    runs = [("astar(lmcut())", budget, "LM-cut")]
    if fallback is not None:
        runs.append((fallback[0], fallback[1], fallback[0]))
    seconds, bound = 0.0, 0
    for search, limit, label in runs:
        run = _run(domain_text, problem_text, search=search, alias=None, budget_s=limit)
        if run.unsolvable:
            raise Unsolvable(f"Fast Downward proved the problem unsolvable: A* with {label} exhausted the search "
                             f"space in {run.seconds:.1f} s")
        seconds += run.seconds
        bound = max(bound, run.bound)
        if run.finished and run.steps is not None:
            cost = float(len(run.steps))
            return Reference(answer=plan_text(run.steps), cost=cost, lower_bound=cost, proven=True,
                             bound_method=f"A* with {label} (admissible) completed: the plan is optimal",
                             solver=f"fast-downward {search}", seconds=round(seconds, 3)), run.steps
    lama_budget = max(budget, 30.0)
    lama = _run(domain_text, problem_text, search=None, alias="lama-first", budget_s=lama_budget)
    if lama.unsolvable:
        raise Unsolvable(f"Fast Downward proved the problem unsolvable: LAMA exhausted the search space in "
                         f"{lama.seconds:.1f} s")
    if lama.steps is None:
        tried = ", ".join(f"A* with {r[2]} {r[1]:g} s" for r in runs)
        raise OutOfBudget(f"Fast Downward found no plan within its budget ({tried}, LAMA {lama_budget:g} s); "
                          f"the problem may still be solvable with a larger --budget")
    cost = float(len(lama.steps))
    low = min(float(bound), cost)
    return Reference(answer=plan_text(lama.steps), cost=cost, lower_bound=low, proven=low >= cost,
                     bound_method=f"largest f-value of A* with {' then '.join(r[2] for r in runs)} (admissible) "
                     f"within its budget", solver="fast-downward lama-first",
                     seconds=round(seconds + lama.seconds, 3)), lama.steps
