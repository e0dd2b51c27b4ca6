"""Which of a task's instances a run evaluates."""

from __future__ import annotations

from csp.tasks.base import Instance


def select(instances: list[Instance], *, n: int | None, tiers: list[int] | None, ids: list[str] | None) -> list[Instance]:
    """The instances a run evaluates, in stored order; unknown ids and tiers are errors."""
    chosen = instances
    if ids:
        known = {inst.id for inst in instances}
        missing = [i for i in ids if i not in known]
        if missing:
            raise ValueError(f"unknown instance ids: {', '.join(missing)}")
        wanted = set(ids)
        chosen = [inst for inst in chosen if inst.id in wanted]
    if tiers:
        present = {inst.tier for inst in instances}
        missing_tiers = [t for t in tiers if t not in present]
        if missing_tiers:
            raise ValueError(f"unknown tiers: {missing_tiers}; the task has tiers {sorted(present)}")
        chosen = [inst for inst in chosen if inst.tier in set(tiers)]
    return chosen[:n] if n else chosen
