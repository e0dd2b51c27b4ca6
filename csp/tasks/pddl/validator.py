"""The family's own strict validator: ground each step, simulate, first failing rule, then the goal.

Verdict codes, checked in this order per step: `unknown_action`, `wrong_arity`, `unknown_object`,
`wrong_type`, `precondition_unsatisfied` (the first precondition, in the schema's order, that does
not hold); after the last step `goal_not_reached` (the first goal literal that does not hold).
Cost: the number of steps (unit action costs).
"""

from __future__ import annotations

from csp.tasks.base import Verdict
from csp.tasks.pddl.grounding import Illegal, State, apply, goal_unmet
from csp.tasks.pddl.models import Domain, GroundAction, Problem


def simulate(domain: Domain, problem: Problem, steps: list[GroundAction]) -> list[State]:
    """The states before and after every step; Illegal (with `.step`) at the first illegal one."""
    states = [frozenset(problem.init)]
    for k, action in enumerate(steps):
        try:
            states.append(apply(domain, problem, states[-1], action))
        except Illegal as err:
            err.step = k
            raise
    return states


def validate(domain: Domain, problem: Problem, steps: list[GroundAction]) -> Verdict:
    """The verdict on a plan: valid with its cost, or the first rule broken with step and action."""
    try:
        states = simulate(domain, problem, steps)
    except Illegal as err:
        step = err.step
        assert step is not None  # simulate names the step of every Illegal it raises
        return Verdict.fail(err.code, f"step {step + 1} {steps[step].text()}: {err.message}", step=step)
    unmet = goal_unmet(problem, states[-1])
    if unmet is not None:
        return Verdict.fail("goal_not_reached", f"after {len(steps)} steps the goal {unmet.text()} does not hold",
                            step=len(steps) - 1 if steps else None)
    return Verdict.ok(f"goal reached in {len(steps)} steps", cost=float(len(steps)))
