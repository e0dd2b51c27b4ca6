"""Ferry: one ferry carries one car at a time between locations."""

from __future__ import annotations

import random

from csp.tasks.pddl.generators.text import problem_text


def generate(params: dict, rng: random.Random) -> str:
    """Cars and the ferry at random locations; each car's goal location at random."""
    locations = [f"loc{k + 1}" for k in range(int(params["locations"]))]
    cars = [f"car{k + 1}" for k in range(int(params["cars"]))]
    init = [("at-ferry", rng.choice(locations)), ("empty-ferry",)] + [("at", c, rng.choice(locations)) for c in cars]
    goal = [("at", c, rng.choice(locations)) for c in cars]
    return problem_text("ferry", "ferry", {"car": cars, "location": locations}, init, goal)
