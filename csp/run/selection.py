"""Which of a task's instances a run evaluates."""

from __future__ import annotations

from csp.tasks.base import Instance


def select(instances: list[Instance], *, n: int | None, tiers: list[int] | None, ids: list[str] | None) -> list[Instance]:
    """The instances a run evaluates, in stored order; unknown ids and tiers are errors."""
    chosen = instances
    # An empty list selects nothing; running everything instead would be a surprise (and, with a real model, a bill).
    for name, given in (("ids", ids), ("tiers", tiers)):
        if given is not None and not given:
            raise ValueError(f"{name}=[] selects no instance: name some (e.g. ids=[t1_00] or tiers=[1,2]), "
                             f"or leave {name} out to run every instance")
    if ids:
        known = {name for inst in instances for name in inst.names()}  # an id, or an imported file's name
        missing = [i for i in ids if i not in known]
        if missing:
            raise ValueError(f"unknown instance ids: {', '.join(missing)}")
        wanted = set(ids)
        chosen = [inst for inst in chosen if wanted.intersection(inst.names())]
    if tiers:
        present = {inst.tier for inst in instances}
        missing_tiers = [t for t in tiers if t not in present]
        if missing_tiers:
            raise ValueError(f"unknown tiers: {missing_tiers}; the task has tiers {sorted(present)}")
        chosen = [inst for inst in chosen if inst.tier in set(tiers)]
    return chosen[:n] if n else chosen
