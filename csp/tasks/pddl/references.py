"""Reference plans from Fast Downward (through up-fast-downward).

A* with LM-cut inside the budget proves its plan optimal (LM-cut is admissible). Otherwise
LAMA's first plan is stored, unproven, with an admissible bound: the largest f-value A* reached
(every open node's f is at most the optimum while the optimal path is open), at least LM-cut's
value at the initial state.
"""

from __future__ import annotations

import re
import time

from pydantic import BaseModel

from csp.tasks.base import Reference
from csp.tasks.pddl.models import GroundAction
from csp.tasks.pddl.reader import up_problem

_F_LAYER = re.compile(r"\bf = (\d+)")
_INITIAL_H = re.compile(r"Initial heuristic value for lmcut: (\d+)")
DEFAULT_BUDGET_S = 2.0


class FdRun(BaseModel):
    """One Fast Downward run: its plan (if any), whether it finished, and the bound its log shows."""

    steps: list[GroundAction] | None
    finished: bool
    bound: int
    seconds: float


def _run(domain_text: str, problem_text: str, *, search: str | None, alias: str | None, budget_s: float) -> FdRun:
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    get_environment().credits_stream = None
    problem = up_problem(domain_text, problem_text)
    params: dict[str, str] = {"fast_downward_search_time_limit": f"{max(1, round(budget_s))}s"}
    if search:
        params["fast_downward_search_config"] = search
    if alias:
        params["fast_downward_alias"] = alias
    start = time.perf_counter()
    with OneshotPlanner(name="fast-downward", params=params) as planner:
        result = planner.solve(problem)
    seconds = time.perf_counter() - start
    log = "\n".join(m.message for m in result.log_messages or [])
    bound = max([0, *map(int, _F_LAYER.findall(log)), *map(int, _INITIAL_H.findall(log))])
    steps = None
    if result.plan is not None:
        steps = [GroundAction(name=a.action.name.lower(), args=tuple(str(p).lower() for p in a.actual_parameters))
                 for a in result.plan.actions]
    finished = result.status.name in {"SOLVED_SATISFICING", "SOLVED_OPTIMALLY"} and "Solution found" in log
    return FdRun(steps=steps, finished=finished, bound=bound, seconds=seconds)


def solve(domain_text: str, problem_text: str, budget_s: float | None = None,
          fallback: tuple[str, float] | None = None) -> tuple[Reference, list[GroundAction]]:
    """The reference of a problem and its plan; RuntimeError when no planner finds a plan.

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
        seconds += run.seconds
        bound = max(bound, run.bound)
        if run.finished and run.steps is not None:
            cost = float(len(run.steps))
            return Reference(answer=plan_text(run.steps), cost=cost, lower_bound=cost, proven=True,
                             bound_method=f"A* with {label} (admissible) completed: the plan is optimal",
                             solver=f"fast-downward {search}", seconds=round(seconds, 3)), run.steps
    lama = _run(domain_text, problem_text, search=None, alias="lama-first", budget_s=max(budget, 30.0))
    if lama.steps is None:
        raise RuntimeError("Fast Downward found no plan (A* and LAMA)")
    cost = float(len(lama.steps))
    low = min(float(bound), cost)
    return Reference(answer=plan_text(lama.steps), cost=cost, lower_bound=low, proven=low >= cost,
                     bound_method=f"largest f-value of A* with {' then '.join(r[2] for r in runs)} (admissible) "
                     f"within its budget", solver="fast-downward lama-first",
                     seconds=round(seconds + lama.seconds, 3)), lama.steps
