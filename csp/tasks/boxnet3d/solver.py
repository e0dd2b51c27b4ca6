"""BoxNet3D's reference solver: per box its shortest path on the region graph, boxes on borders first; the
sum of those paths bounds every plan's length, so the plan is optimal whenever no border overflows."""

from __future__ import annotations

from csp.tasks.base import PlanRequest
from csp.tasks.boxnet3d.models import OFF, PickPlace
from csp.tasks.boxnet3d.prompt import format_actions, problem_from_text
from csp.tasks.boxnet3d.rules import RegionProblem


def reference_actions(p: RegionProblem) -> tuple[list[PickPlace], int]:
    """Per-box shortest paths, boxes on borders first (frees slots); returns actions and lower bound."""
    paths: dict[str, list[tuple[str, str]]] = {}
    for box in sorted(p.start):
        path = p.box_path(box, p.start[box])
        if path is None:
            where = "outside every zone" if p.start[box] == OFF else f"in {p.start[box]}"
            raise ValueError(f"unsolvable: {box} lies {where} and no arm chain reaches its bowl")
        paths[box] = path
    order = sorted(paths, key=lambda b: (p.zone_kind.get(p.start[b]) != "border", b))
    actions = [PickPlace(arm=arm, box=b, destination=dest) for b in order for arm, dest in paths[b]]
    return actions, sum(len(v) for v in paths.values())



def solve_text(prompt_text: str) -> str:
    """The reference answer for any BoxNet-3D prompt (also a re-planning prompt), wrapped in <<< >>>."""
    actions, _ = reference_actions(problem_from_text(prompt_text))
    return f"<<<\n{format_actions(actions)}\n>>>"


def solve_request(request: PlanRequest) -> str:
    """The reference planner of a closed loop: the reference answer for the prompt of the scene it hands over."""
    return solve_text(request.prompt)
