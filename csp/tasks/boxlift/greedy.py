"""BoxLift heuristics: the published greedy step estimate (the prompt's budget) and a first-fit upper bound."""

from __future__ import annotations

from collections.abc import Sequence

# A step is a list of (box weight, lifter indices) assignments.
Step = list[tuple[int, list[int]]]


def greedy_estimate(boxes: Sequence[int], lifters: Sequence[int]) -> int:
    """Steps used by the published estimate: heaviest box first, each step starts with every lifter
    in list order, a box is taken when the free lifters can carry it, by free lifters in order
    until their capacity reaches its weight."""
    return len(greedy_plan(boxes, lifters))


def greedy_plan(boxes: Sequence[int], lifters: Sequence[int]) -> list[Step]:
    """The plan behind `greedy_estimate`; raises ValueError if some box is heavier than all lifters."""
    if boxes and max(boxes) > sum(lifters):
        raise ValueError("a box is heavier than all lifters together")
    remaining = sorted(boxes, reverse=True)
    plan: list[Step] = []
    while remaining:
        free = list(range(len(lifters)))
        step: Step = []
        i = 0
        while i < len(remaining) and free:
            box = remaining[i]
            if sum(lifters[j] for j in free) < box:
                i += 1
                continue
            used: list[int] = []
            total = 0
            for j in free:
                used.append(j)
                total += lifters[j]
                if total >= box:
                    break
            free = [j for j in free if j not in used]
            step.append((box, used))
            remaining.pop(i)
        plan.append(step)
    return plan


def first_fit_plan(boxes: Sequence[int], lifters: Sequence[int]) -> list[Step]:
    """A tighter heuristic plan: heaviest box first, each box into the first step where some set of
    free lifters carries it, using the set with the least spare capacity (ties: fewest lifters)."""
    if boxes and max(boxes) > sum(lifters):
        raise ValueError("a box is heavier than all lifters together")
    n = len(lifters)
    subsets = sorted(range(1, 1 << n), key=lambda s: (_cap(s, lifters), bin(s).count("1"), s))
    free_masks: list[int] = []
    plan: list[Step] = []
    for box in sorted(boxes, reverse=True):
        # The first step with a free group that carries the box, and there its least-capacity group.
        placed = next(
            ((t, s) for t, free in enumerate(free_masks) for s in subsets if s & free == s and _cap(s, lifters) >= box),
            None,
        )
        if placed is None:
            free_masks.append((1 << n) - 1)
            plan.append([])
            placed = (len(plan) - 1, next(s for s in subsets if _cap(s, lifters) >= box))
        t, choice = placed
        free_masks[t] &= ~choice
        plan[t].append((box, [j for j in range(n) if choice >> j & 1]))
    return plan


def _cap(mask: int, lifters: Sequence[int]) -> int:
    return sum(c for j, c in enumerate(lifters) if mask >> j & 1)
