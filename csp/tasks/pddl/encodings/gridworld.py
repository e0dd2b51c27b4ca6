"""Gridworld in PDDL: free cells are objects, a move goes to a side-adjacent free cell and marks it visited.

Faithful: obstacles are no objects, so no plan enters one or leaves the grid; a move is exactly one cell
to a 4-neighbour (a stay is no action); the goal is every goal cell visited; each action is one move."""

from __future__ import annotations

import json

from csp.tasks.gridworld.task import GridworldInstance, cell_name, parse_cell
from csp.tasks.pddl.encoding import EncodingError, PddlEncoding
from csp.tasks.pddl.generators.text import problem_text
from csp.tasks.pddl.models import GroundAction

DOMAIN = """; Gridworld: one robot visits every goal cell, moving between side-adjacent free cells.
(define (domain gridworld)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (at ?c - cell) (adjacent ?a - cell ?b - cell) (visited ?c - cell))
  (:action move
    :parameters (?from - cell ?to - cell)
    :precondition (and (at ?from) (adjacent ?from ?to))
    :effect (and (not (at ?from)) (at ?to) (visited ?to))))
"""


def cell_object(name: str) -> str:
    """A cell's PDDL object: `C2,3` is `c2_3`."""
    here = parse_cell(name)
    assert here is not None, name
    return f"c{here[0]}_{here[1]}"


class GridworldEncoding(PddlEncoding):
    """The encoding of the module docstring."""

    def domain(self) -> str:
        return DOMAIN

    def problem(self, instance: GridworldInstance) -> str:
        blocked = set(instance.obstacles)
        free = [cell_name(r, c) for r in range(1, instance.rows + 1) for c in range(1, instance.cols + 1)
                if cell_name(r, c) not in blocked]
        adjacent = []
        for name in free:
            r, c = parse_cell(name) or (0, 0)
            for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
                other = cell_name(r + dr, c + dc)
                if other in free:
                    adjacent.append(("adjacent", cell_object(name), cell_object(other)))
        init = [("at", cell_object(instance.start)), ("visited", cell_object(instance.start)), *adjacent]
        goal = [("visited", cell_object(g)) for g in instance.goals]
        return problem_text(instance.id.replace("_", "-"), "gridworld", {"cell": [cell_object(n) for n in free]},
                            init, goal)

    def answer(self, instance: GridworldInstance, plan: list[GroundAction]) -> str:
        cells = [instance.start]
        for action in plan:
            if action.name != "move" or len(action.args) != 2:
                raise EncodingError(f"{action.text()} is not a move of the gridworld domain")
            row, _, col = action.args[1].removeprefix("c").partition("_")
            if not (row.isdigit() and col.isdigit()):
                raise EncodingError(f"{action.args[1]} is not a cell of the gridworld domain")
            cells.append(cell_name(int(row), int(col)))
        return f"<<<{json.dumps(cells)}>>>"


ENCODING = GridworldEncoding()
