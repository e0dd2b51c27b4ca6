"""Shape Formation's reference solver: the fast planner's plan (`csp.tasks.shape_formation.plan`) improved
by the exact A* (`csp.tasks.shape_formation.exact`) on grid points, with its cost, bound and proof status.
Deterministic: the same on every machine. Each problem is solved once per process (the generator's solve
is reused when freezing stores the reference)."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from csp.tasks.shape_formation import exact as shape_exact
from csp.tasks.shape_formation import plan as shape_plan
from csp.tasks.shape_formation.models import XY, Move, ShapeFormationInstance
from csp.tasks.shape_formation.rules import scene_of


@dataclass(frozen=True)
class Solved:
    """A reference plan on grid points with its cost, a lower bound on every valid plan and the proof status."""

    moves: list[Move]
    cost: float
    lower_bound: float
    proven: bool
    status: str
    seconds: float


_SOLVED: dict[str, Solved] = {}  # the generator's solve, reused when freezing stores the reference


def _problem_key(inst: ShapeFormationInstance) -> str:
    # The time limit is left out: the reference is solved before the limit is set from it.
    data = inst.model_dump(mode="json", exclude={"id", "seed", "tier", "reference", "t_max"})
    return repr(sorted(data.items()))


def solve_reference(inst: ShapeFormationInstance) -> Solved | None:
    """The exact planner (A*, started from the fast planner's plan) on grid points; deterministic."""
    key = _problem_key(inst)
    if key in _SOLVED:
        return _SOLVED[key]
    began = time.perf_counter()
    scene = scene_of(inst)
    hint = shape_plan.reference(scene, inst.phases)
    exact = shape_exact.solve_exact(scene, inst.phases, hint)
    if exact is not None:
        order, placement = exact.order, exact.placement
    elif hint is not None:
        order, placement = hint
    else:
        return None
    moves = [Move(box=n, place=placement[n]) for n in order]
    travel = sum(math.dist(a, b) for a, b in _legs(inst, moves))
    cost = travel / inst.arm.v_max + 2 * inst.arm.handle_time * len(moves)
    bound = max(exact.lower_bound if exact else 0.0, shape_plan.lower_bound(scene, 0.0))
    proven = exact is not None and exact.optimal and cost - bound <= 1e-6
    solved = Solved(moves=moves, cost=cost, lower_bound=min(bound, cost), proven=proven,
                    status=exact.status if exact else "no CP-SAT plan", seconds=time.perf_counter() - began)
    _SOLVED[key] = solved
    return solved


def _legs(inst: ShapeFormationInstance, moves: list[Move]) -> list[tuple[XY, XY]]:
    legs, pos = [], inst.arm.home
    for m in moves:
        start = inst.boxes[m.box].position
        legs += [(pos, start), (start, m.place)]
        pos = m.place
    return legs



def forget_solves() -> None:
    """Drop the solves kept so far, so the next `solve_reference` of each problem runs afresh (for timing)."""
    _SOLVED.clear()
