"""Logistics: trucks move packages within a city, airplanes between the cities' airports."""

from __future__ import annotations

import random

from csp.tasks.pddl.generators.text import problem_text


def generate(params: dict, rng: random.Random) -> str:
    """One truck per city, planes at random airports, packages at random places with random goals."""
    n_cities, n_locs = int(params["cities"]), int(params["locations"])
    cities = [f"city{c + 1}" for c in range(n_cities)]
    places = {c: [f"c{k + 1}-l{j + 1}" for j in range(n_locs)] for k, c in enumerate(cities)}
    airports = [places[c][0] for c in cities]
    others = [p for c in cities for p in places[c][1:]]
    trucks = [f"truck{k + 1}" for k in range(n_cities)]
    planes = [f"plane{k + 1}" for k in range(int(params["planes"]))]
    packages = [f"pkg{k + 1}" for k in range(int(params["packages"]))]
    everywhere = [p for c in cities for p in places[c]]
    init = [("in-city", p, c) for c in cities for p in places[c]]
    init += [("at", t, rng.choice(places[c])) for t, c in zip(trucks, cities, strict=True)]
    init += [("at", a, rng.choice(airports)) for a in planes]
    init += [("at", p, rng.choice(everywhere)) for p in packages]
    goal = [("at", p, rng.choice(everywhere)) for p in packages]
    return problem_text("logistics", "logistics", {"truck": trucks, "airplane": planes, "package": packages,
                                                   "city": cities, "airport": airports, "location": others}, init, goal)
