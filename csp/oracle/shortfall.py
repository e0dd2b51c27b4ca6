"""Why the step-wise oracle left an instance unsolved: proven impossible within the step limit, or not proven.

Harness-side only: read from the instance, its reference and the oracle's own search after the run, never
shown to a method or a model. A proof is a lower bound on the joint steps (or the time) any step-wise run
needs, above what the run may use:

* path tasks: every move a robot makes is a move of its skill library from where it stands, so its fewest
  library moves into its goal (the other robots ignored) bound the steps, and its least travel time over
  them must fit T (csp.oracle.coordination.library_bounds);
* discrete tasks: a reference proven optimal whose cost counts its steps bounds the steps of any plan.

Otherwise the reason says what the oracle did (no coordinated plan within its route budget, a plan longer
than the limit, a run that left its plan) and that it is not proven.
"""

from __future__ import annotations

from typing import Any

from csp.oracle.coordination import MAX_ROUTES, library_bounds, search_of
from csp.oracle.unsolved import Unsolved
from csp.tasks.base import Instance, ReplayableTask, StepwiseTask
from csp.tasks.motion_rules import MotionInstance


def why_unsolved(task: StepwiseTask[Any], instance: Instance, step_limit: int) -> Unsolved:
    """The reason the oracle's step-wise run of `instance` ended short of the goal (the module docstring)."""
    if isinstance(instance, MotionInstance):
        return _path(task, instance, step_limit)
    return _discrete(task, instance, step_limit)


def _path(task: StepwiseTask[Any], instance: MotionInstance, step_limit: int) -> Unsolved:
    bounds = library_bounds(instance)
    for bound in bounds:
        if bound.moves is None:
            return Unsolved(proven=True, step_limit=step_limit,
                            reason=f"{bound.robot}'s skill library has no route into its goal")
        if bound.seconds is not None and bound.seconds > instance.t_max + 1e-6:
            return Unsolved(proven=True, step_limit=step_limit,
                            reason=f"{bound.robot}'s fastest route over its skill library takes {bound.seconds:.2f} s, "
                                   f"over T = {instance.t_max:g} s")
    needed = max(bounds, key=lambda b: b.moves or 0)
    fewest = needed.moves or 0
    if step_limit < fewest:
        return Unsolved(proven=True, step_limit=step_limit, steps_needed=fewest,
                        reason=f"the step limit {step_limit} is below the {fewest} steps {needed.robot} needs at "
                               "least (its fewest moves over its skill library, the other robots ignored)")
    needs = f"the skill library bounds the steps at {fewest}"
    search = search_of(getattr(task, "name", ""), instance)
    if search is None:
        reason = f"the oracle's coordinated plan search did not run in this process ({needs})"
    elif search.steps is None:
        reason = (f"no coordinated plan within {MAX_ROUTES} routes ({search.routes} routes over {search.orders} "
                  f"orders searched; {needs})")
    elif search.steps > step_limit:
        reason = f"the coordinated plan takes {search.steps} steps, over the step limit {step_limit} ({needs})"
    else:
        reason = f"the run left the oracle's coordinated plan of {search.steps} steps ({needs})"
    return Unsolved(proven=False, step_limit=step_limit, steps_needed=fewest, reason=reason)


def _discrete(task: StepwiseTask[Any], instance: Instance, step_limit: int) -> Unsolved:
    reference = instance.reference
    if reference is None or not isinstance(task, ReplayableTask):
        return Unsolved(proven=False, step_limit=step_limit, reason="no reference plan to bound the steps")
    parse = getattr(task, "parse", None)
    try:
        steps = len(task.plan_steps(instance, parse(reference.answer))) if parse is not None else None
    except (NotImplementedError, AttributeError, TypeError, ValueError):
        steps = None
    if steps is None:
        return Unsolved(proven=False, step_limit=step_limit, reason="the reference plan does not cut into steps")
    counts_steps = reference.proven and reference.cost == steps
    if step_limit < steps and counts_steps:
        return Unsolved(proven=True, step_limit=step_limit, steps_needed=steps,
                        reason=f"the step limit {step_limit} is below the reference's {steps} steps, "
                               "a proven optimum of a cost that counts steps")
    if step_limit < steps:
        return Unsolved(proven=False, step_limit=step_limit,
                        reason=f"the reference takes {steps} steps, over the step limit {step_limit}, but its cost "
                               "is not a proven count of steps")
    return Unsolved(proven=False, step_limit=step_limit, steps_needed=steps if counts_steps else None,
                    reason=f"the run did not follow the reference's {steps} steps to the goal")
