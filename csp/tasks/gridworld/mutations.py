"""Canonical mutations of a valid Gridworld walk, one broken rule each (see `csp.tasks.mutation`)."""

from __future__ import annotations

import json

from csp.tasks.gridworld.task import GridworldInstance, GridworldPlan, cell_name, parse_cell
from csp.tasks.mutation import Mutation


def canonical_mutations(instance: GridworldInstance, plan: GridworldPlan) -> list[Mutation]:
    """A walk with a bad start, a repeated cell, a jump, a step into an obstacle, a cell off the grid,
    and the walk cut to its start (which misses the goals)."""
    cells = list(plan.cells)
    start = parse_cell(instance.start)
    assert start is not None  # the instance validates its start cell
    grid = [(r, c) for r in range(1, instance.rows + 1) for c in range(1, instance.cols + 1)]
    obstacles = {parse_cell(o) for o in instance.obstacles}
    out = [
        Mutation(what="the walk repeats its start cell", code="stayed_in_place", step=1,
                 answer=json.dumps([cells[0], *cells])),
        Mutation(what="a cell off the grid is appended", code="off_grid", step=len(cells),
                 answer=json.dumps([*cells, cell_name(instance.rows + 1, 1)])),
    ]
    other = next((rc for rc in grid if rc != start), None)
    if other is not None:
        out.append(Mutation(what="the walk starts elsewhere", code="wrong_start", step=0,
                            answer=json.dumps([cell_name(*other), *cells[1:]])))
    far = next((rc for rc in grid if abs(rc[0] - start[0]) + abs(rc[1] - start[1]) >= 2 and rc not in obstacles), None)
    if far is not None:
        out.append(Mutation(what="the walk jumps from its start", code="not_adjacent", step=1,
                            answer=json.dumps([cells[0], cell_name(*far), *cells[1:]])))
    for i, name in enumerate(cells):
        r, c = parse_cell(name) or start
        blocked = next((n for n in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)) if n in obstacles), None)
        if blocked is not None:
            out.append(Mutation(what="the walk steps into an obstacle", code="obstacle", step=i + 1,
                                answer=json.dumps([*cells[:i + 1], cell_name(*blocked)])))
            break
    if any(parse_cell(g) != start for g in instance.goals):
        out.append(Mutation(what="the walk stops at its start", code="goals_missed", step=0,
                            answer=json.dumps(cells[:1])))
    return out
