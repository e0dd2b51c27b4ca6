"""Miconic: an elevator serves passengers from their origin floor to their destination floor."""

from __future__ import annotations

import random

from csp.tasks.pddl.generators.text import Atom, problem_text


def generate(params: dict, rng: random.Random) -> str:
    """Each passenger's origin and destination are two different random floors; the lift starts anywhere."""
    floors = [f"f{k + 1}" for k in range(int(params["floors"]))]
    people = [f"p{k + 1}" for k in range(int(params["passengers"]))]
    init: list[Atom] = [("above", floors[i], floors[j]) for i in range(len(floors)) for j in range(i + 1, len(floors))]
    init.append(("lift-at", rng.choice(floors)))
    for p in people:
        origin, dest = rng.sample(floors, 2)
        init += [("origin", p, origin), ("destin", p, dest)]
    goal = [("served", p) for p in people]
    return problem_text("miconic", "miconic", {"passenger": people, "floor": floors}, init, goal)
