"""BoxLift's rules: the rule an assignment breaks, and the strict verdict over a plan's steps."""

from __future__ import annotations

from collections import Counter

from csp.tasks.base import Verdict
from csp.tasks.boxlift.models import Assignment, BoxLiftInstance, BoxLiftPlan


def assignment_problem(
    instance: BoxLiftInstance, a: Assignment, remaining: Counter[int], known: set[int], used: set[int]
) -> tuple[str, str] | None:
    """The rule an assignment breaks (code, sentence), checked in the published checker's order."""
    if a.weight not in known:
        return "unknown_weight", f"no box weighs {a.weight}"
    if remaining[a.weight] <= 0:
        return "box_not_remaining", f"no box of weight {a.weight} is left to lift"
    bad = [j for j in a.lifters if not 0 <= j < len(instance.lifters)]
    if bad:
        return "bad_lifter_index", f"lifter index {bad[0]} is not in 0..{len(instance.lifters) - 1}"
    seen: set[int] = set()
    for j in a.lifters:
        if j in used or j in seen:
            return "lifter_reused", f"lifter {j} lifts more than one box (or is listed twice) in this step"
        seen.add(j)
    total = sum(instance.lifters[j] for j in a.lifters)
    if total < a.weight:
        return "over_capacity", f"lifters {a.lifters} carry {total}, less than the box weight {a.weight}"
    return None


def validate_strict(instance: BoxLiftInstance, plan: BoxLiftPlan) -> Verdict:
    """The strict verdict: each step's assignments judged in order within the step budget, then no box left."""
    remaining = Counter(instance.boxes)
    known = set(instance.boxes)
    counted = 0

    def stats() -> dict[str, float]:
        left = sum(remaining.values())
        return {
            "steps": float(len(plan.steps)),
            "budget": float(instance.step_budget),
            "lifted_fraction": 1 - left / len(instance.boxes),
            "lifted_weight_fraction": 1
            - sum(w * n for w, n in remaining.items()) / sum(instance.boxes),
        }

    for s, step in enumerate(plan.steps):
        if s >= instance.step_budget:
            # The constructor, not Verdict.fail: computed metrics come as a mapping, not as named floats.
            return Verdict(valid=False, code="over_budget",
                           message=f"the plan has {len(plan.steps)} steps, over the budget of {instance.step_budget}",
                           step=s, metrics=stats())
        counted = s + 1
        if step.assignments is None:
            return Verdict(valid=False, code="malformed", message=f"step {s + 1}: {step.error}", step=s,
                           metrics=stats())
        used: set[int] = set()
        for a in step.assignments:
            problem = assignment_problem(instance, a, remaining, known, used)
            if problem is not None:
                return Verdict(valid=False, code=problem[0], message=f"step {s + 1}: {problem[1]}", step=s,
                               metrics=stats())
            remaining[a.weight] -= 1
            used.update(a.lifters)
    left = sorted((w for w, n in remaining.items() for _ in range(n)), reverse=True)
    if left:
        return Verdict(valid=False, code="boxes_left", message=f"{len(left)} boxes are never lifted: {left}",
                       metrics=stats())
    return Verdict.ok(f"all boxes lifted in {counted} steps", cost=float(counted), **stats())
