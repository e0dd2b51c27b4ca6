"""Mutated plans for cross-checking validators: dropped, swapped, duplicated, illegal and wrong-object steps."""

from __future__ import annotations

import random

from csp.tasks.pddl.models import Domain, GroundAction, Problem

KINDS = ("dropped", "swapped", "duplicated", "illegal_action", "wrong_object", "unknown_action", "wrong_arity")


def mutate(domain: Domain, problem: Problem, steps: list[GroundAction], kind: str,
           rng: random.Random) -> list[GroundAction]:
    """One mutation of `kind` of a non-empty plan (a copy; the plan itself is unchanged)."""
    out = list(steps)
    k = rng.randrange(len(out))
    if kind == "dropped":
        del out[k]
    elif kind == "swapped" and len(out) > 1:
        j = rng.randrange(len(out) - 1)
        out[j], out[j + 1] = out[j + 1], out[j]
    elif kind == "duplicated":
        out.insert(k, out[k])
    elif kind == "illegal_action":
        schema = rng.choice(domain.schemas)
        args = tuple(rng.choice(problem.objects_of(domain, p.type) or sorted(problem.objects))
                     for p in schema.parameters)
        out[k] = GroundAction(name=schema.name, args=args)
    elif kind == "wrong_object" and out[k].args:
        i = rng.randrange(len(out[k].args))
        args = list(out[k].args)
        args[i] = rng.choice(sorted(problem.objects))
        out[k] = GroundAction(name=out[k].name, args=tuple(args))
    elif kind == "unknown_action":
        out[k] = GroundAction(name=out[k].name + "-x", args=out[k].args)
    elif kind == "wrong_arity":
        out[k] = GroundAction(name=out[k].name, args=out[k].args[:-1] if out[k].args else ("x",))
    return out
