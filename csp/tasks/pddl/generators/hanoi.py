"""Towers of Hanoi from any legal configuration to any other, on three or more pegs."""

from __future__ import annotations

import random

from csp.tasks.pddl.generators.text import problem_text


def _configuration(discs: list[str], pegs: list[str], rng: random.Random) -> list[tuple[str, ...]]:
    """Each disc on a random peg, stacked largest first: the `on` and `clear` facts."""
    where = {d: rng.choice(pegs) for d in discs}
    facts: list[tuple[str, ...]] = []
    for peg in pegs:
        below = peg
        for d in reversed(discs):  # discs are listed smallest first
            if where[d] == peg:
                facts.append(("on", d, below))
                below = d
        facts.append(("clear", below))
    return facts


def generate(params: dict, rng: random.Random) -> str:
    """Random start and goal configurations (their `on` facts are the goal)."""
    discs = [f"d{k + 1}" for k in range(int(params["discs"]))]  # d1 is the smallest
    pegs = [f"peg{k + 1}" for k in range(int(params["pegs"]))]
    init = _configuration(discs, pegs, rng)
    init += [("smaller", d, p) for d in discs for p in pegs]
    init += [("smaller", a, b) for i, a in enumerate(discs) for b in discs[i + 1:]]
    goal = [f for f in _configuration(discs, pegs, rng) if f[0] == "on"]
    return problem_text("hanoi", "hanoi", {"disc": discs, "peg": pegs}, init, goal)
