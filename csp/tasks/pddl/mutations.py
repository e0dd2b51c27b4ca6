"""Mutated plans: for cross-checking validators (dropped, swapped, duplicated, illegal and wrong-object steps)
and the contract test's canonical mutations, one broken rule each."""

from __future__ import annotations

import random

from csp.tasks.mutation import Mutation
from csp.tasks.pddl.answer import PddlPlan
from csp.tasks.pddl.family import PddlInstance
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
        changed = list(out[k].args)
        changed[i] = rng.choice(sorted(problem.objects))
        out[k] = GroundAction(name=out[k].name, args=tuple(changed))
    elif kind == "unknown_action":
        out[k] = GroundAction(name=out[k].name + "-x", args=out[k].args)
    elif kind == "wrong_arity":
        out[k] = GroundAction(name=out[k].name, args=out[k].args[:-1] if out[k].args else ("x",))
    return out


NativeMove = tuple[str, int, int]


def mutate_native_moves(moves: list[NativeMove], blocks: list[str], goal: list[list[str]],
                        rng: random.Random) -> list[NativeMove]:
    """One mutation of a native Blocksworld plan (`goal`: its final stacks): a move dropped, swapped with
    the next, duplicated, replaced by a random move (stack numbers up to one past the last, so unknown
    stacks occur), or a detour at the end (a top block moved away and back: still a plan)."""
    out = list(moves)
    n_stacks = len(goal)
    k = rng.randrange(len(out))
    kind = rng.choice(["dropped", "swapped", "duplicated", "random", "detour"])
    if kind == "dropped":
        del out[k]
    elif kind == "swapped" and k + 1 < len(out):
        out[k], out[k + 1] = out[k + 1], out[k]
    elif kind == "duplicated":
        out.insert(k, out[k])
    elif kind == "detour":
        src = rng.choice([i for i, s in enumerate(goal, 1) if s])
        dst = rng.choice([j for j in range(1, n_stacks + 1) if j != src])
        out += [(goal[src - 1][-1], src, dst), (goal[src - 1][-1], dst, src)]
    else:
        out[k] = (rng.choice(blocks), rng.randint(1, n_stacks), rng.randint(1, n_stacks + 1))
    return out


def canonical_mutations(instance: PddlInstance, plan: PddlPlan) -> list[Mutation]:
    """The first step broken in each way the rules name, and the last step dropped (a plan with no
    step to spare, such as a reference, then misses the goal): the contract test's mutations."""
    from csp.tasks.base import get_task  # the registry imports this family, so it is reached late

    task = get_task(instance.task)

    def answer(steps: list[GroundAction]) -> str:
        return task.format_answer(instance, PddlPlan(steps=steps))

    if not plan.steps:
        return []
    first, rest = plan.steps[0], plan.steps[1:]
    out = [
        Mutation(what="the first step names an action the domain lacks", code="unknown_action", step=0,
                 answer=answer([GroundAction(name=first.name + "-x", args=first.args), *rest])),
        Mutation(what="the first step gets one object too many", code="wrong_arity", step=0,
                 answer=answer([GroundAction(name=first.name, args=(*first.args, first.args[0] if first.args else "x")),
                                *rest])),
    ]
    if len(plan.steps) > 1:  # an empty answer is malformed, not a plan
        out.append(Mutation(what="the last step is dropped", code="goal_not_reached", step=len(plan.steps) - 2,
                            answer=answer(plan.steps[:-1])))
    if first.args:
        out.append(Mutation(what="the first step names an object the problem lacks", code="unknown_object", step=0,
                            answer=answer([GroundAction(name=first.name, args=("no-such-object", *first.args[1:])),
                                           *rest])))
    return out
