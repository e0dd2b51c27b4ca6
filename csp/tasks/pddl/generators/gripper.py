"""Gripper with several rooms: a two-handed robot carries balls between rooms."""

from __future__ import annotations

import random

from csp.tasks.pddl.generators.text import Atom, problem_text


def generate(params: dict, rng: random.Random) -> str:
    """Balls and the robot in random rooms; each ball's goal room drawn at random."""
    rooms = [f"room{k + 1}" for k in range(int(params["rooms"]))]
    balls = [f"ball{k + 1}" for k in range(int(params["balls"]))]
    init: list[Atom] = [("at-robby", rng.choice(rooms)), ("free", "left"), ("free", "right")]
    init += [("at", b, rng.choice(rooms)) for b in balls]
    goal = [("at", b, rng.choice(rooms)) for b in balls]
    return problem_text("gripper", "gripper", {"room": rooms, "ball": balls, "gripper": ["left", "right"]}, init, goal)
