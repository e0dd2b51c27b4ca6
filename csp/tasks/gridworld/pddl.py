"""Gridworld in PDDL: free cells are objects, a move goes to a side-adjacent free cell and marks it visited.

Faithful: obstacles are no objects, so no plan enters one or leaves the grid; a move is exactly one cell
to a 4-neighbour (a stay is no action); the goal is every goal cell visited; each action is one move."""

from __future__ import annotations

import itertools
import json

from csp.tasks.gridworld.task import GridworldInstance, GridworldPlan, cell_name, parse_cell
from csp.tasks.offers import EncodingError, PddlAtom, PddlProblem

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
    if here is None:
        raise EncodingError(f"{name!r} names no cell")
    return f"c{here[0]}_{here[1]}"


class GridworldEncoding:
    """The encoding of the module docstring."""

    def domain(self) -> str:
        return DOMAIN

    def problem(self, instance: GridworldInstance) -> PddlProblem:
        """The free cells, the robot at the start (visited), side-adjacency both ways; every goal visited."""
        blocked = set(instance.obstacles)
        free = [cell_name(r, c) for r in range(1, instance.rows + 1) for c in range(1, instance.cols + 1)
                if cell_name(r, c) not in blocked]
        adjacent: list[PddlAtom] = []
        for name in free:
            r, c = parse_cell(name) or (0, 0)
            for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
                other = cell_name(r + dr, c + dc)
                if other in free:
                    adjacent.append(("adjacent", cell_object(name), cell_object(other)))
        init: list[PddlAtom] = [("at", cell_object(instance.start)), ("visited", cell_object(instance.start)), *adjacent]
        goal: list[PddlAtom] = [("visited", cell_object(g)) for g in instance.goals]
        return PddlProblem(name=instance.id.replace("_", "-"), domain="gridworld",
                           objects={"cell": [cell_object(n) for n in free]}, init=init, goal=goal)

    def answer(self, instance: GridworldInstance, plan: list[PddlAtom]) -> str:
        """The walk of a plan's moves, from the start, as the JSON list of cell names."""
        cells = [instance.start]
        for action in plan:
            if action[0] != "move" or len(action) != 3:
                raise EncodingError(f"({' '.join(action)}) is not a move of the gridworld domain")
            row, _, col = action[2].removeprefix("c").partition("_")
            if not (row.isdigit() and col.isdigit()):
                raise EncodingError(f"{action[2]} is not a cell of the gridworld domain")
            cells.append(cell_name(int(row), int(col)))
        return f"<<<{json.dumps(cells)}>>>"

    def steps(self, instance: GridworldInstance, plan: GridworldPlan) -> list[PddlAtom]:
        """A move between each two consecutive cells of the walk (EncodingError for a name that is no cell)."""
        return [("move", cell_object(a), cell_object(b)) for a, b in itertools.pairwise(plan.cells)]


ENCODING = GridworldEncoding()
