"""BoxNet3D's rules: the region graph of an instance (which arm reaches which zone and bowl), where each
box lies, which pick_place actions are legal, and the validator over a whole plan (`strict` and `paper`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import networkx as nx

from csp.tasks.base import Scoring, Verdict
from csp.tasks.boxnet3d.models import DONE, OFF, Boxnet3dInstance, PickPlace
from csp.tasks.boxnet3d.sim import layout


@dataclass
class RegionProblem:
    """The region graph and a box placement; built from an instance or from prompt text."""

    reach: dict[str, list[str]]  # arm -> zones
    zone_kind: dict[str, str]  # zone -> region | border
    bowl_zone: dict[str, str]  # bowl -> zone it stands in
    bowl_color: dict[str, str]
    box_color: dict[str, str]
    start: dict[str, str]  # box -> zone, DONE or OFF
    capacity: int
    _graph: Any = field(default=None, repr=False)

    def bowl_of(self, box: str) -> str | None:
        return next((b for b, c in self.bowl_color.items() if c == self.box_color[box]), None)

    def graph(self) -> nx.DiGraph:
        """Zones and bowls as nodes; an edge when one arm reaches both ends (labelled by that arm)."""
        if self._graph is None:
            g = nx.DiGraph()
            for arm in sorted(self.reach):
                zs = self.reach[arm]
                targets = [z for z in zs if self.zone_kind.get(z) == "border"]
                targets += [b for b in sorted(self.bowl_zone) if self.bowl_zone[b] in zs]
                for z in zs:
                    for t in targets:
                        if t != z and not g.has_edge(z, t):
                            g.add_edge(z, t, arm=arm)
            self._graph = g
        return self._graph

    def box_path(self, box: str, zone: str) -> list[tuple[str, str]] | None:
        """Fewest (arm, destination) moves taking `box` from `zone` to its bowl, or None."""
        bowl = self.bowl_of(box)
        g = self.graph()
        if zone == DONE:
            return []
        if bowl is None or zone == OFF or zone not in g or bowl not in g:
            return None
        try:
            nodes = nx.shortest_path(g, zone, bowl)
        except nx.NetworkXNoPath:
            return None
        return [(g.edges[a, b]["arm"], b) for a, b in zip(nodes, nodes[1:], strict=False)]


def box_zone(instance: Boxnet3dInstance, name: str) -> str:
    """DONE if the box's centre lies inside its own bowl, else the zone under it, else OFF."""
    box = instance.boxes[name]
    for bowl in instance.bowls.values():
        if bowl.color == box.color:
            dx, dy = box.position[0] - bowl.center[0], box.position[1] - bowl.center[1]
            if dx * dx + dy * dy <= bowl.radius**2:
                return DONE
    rects = {z: spec.rect for z, spec in instance.zones.items()}
    return layout.zone_at(rects, box.position) or OFF


def problem_of(instance: Boxnet3dInstance) -> RegionProblem:
    rects = {z: spec.rect for z, spec in instance.zones.items()}
    return RegionProblem(
        reach={a: list(s.reach) for a, s in instance.arms.items()},
        zone_kind={z: s.kind for z, s in instance.zones.items()},
        bowl_zone={b: layout.zone_at(rects, s.center) or OFF for b, s in instance.bowls.items()},
        bowl_color={b: s.color for b, s in instance.bowls.items()},
        box_color={b: s.color for b, s in instance.boxes.items()},
        start={b: box_zone(instance, b) for b in instance.boxes},
        capacity=instance.border_capacity,
    )


def check_action(p: RegionProblem, state: dict[str, str], act: PickPlace) -> tuple[str, str] | None:
    """The (code, reason) that makes `act` illegal in `state`, or None when it is legal."""
    if act.arm not in p.reach:
        return "unknown_arm", f"there is no arm {act.arm!r}"
    if act.box not in p.box_color:
        return "unknown_box", f"there is no box {act.box!r}"
    dest = act.destination
    if dest not in p.bowl_zone and p.zone_kind.get(dest) != "border":
        if p.zone_kind.get(dest) == "region":
            return "not_a_destination", f"{dest} is a workspace region; a box goes into a bowl or onto a border zone"
        return "unknown_destination", f"there is no bowl or border zone {dest!r}"
    zone = state[act.box]
    if zone == DONE:
        return "box_already_in_bowl", f"{act.box} is already in its bowl"
    if zone == OFF:
        return "box_unreachable", f"{act.box} lies outside every zone, where no arm reaches"
    reach = p.reach[act.arm]
    if zone not in reach:
        return "box_out_of_reach", f"{act.arm} cannot pick {act.box}: it lies in {zone}, outside {act.arm}'s reach ({', '.join(reach)})"
    if dest in p.bowl_zone:
        if p.bowl_color[dest] != p.box_color[act.box]:
            return "wrong_bowl", f"{act.box} is {p.box_color[act.box]} but {dest} is {p.bowl_color[dest]}"
        if p.bowl_zone[dest] not in reach:
            return "destination_out_of_reach", f"{act.arm} cannot place into {dest}: it stands in {p.bowl_zone[dest]}, outside {act.arm}'s reach ({', '.join(reach)})"
        return None
    if dest not in reach:
        return "destination_out_of_reach", f"{act.arm} cannot place onto {dest}: outside {act.arm}'s reach ({', '.join(reach)})"
    if dest == zone:
        return "no_move", f"{act.box} already lies in {dest}"
    if sum(1 for z in state.values() if z == dest) >= p.capacity:
        return "border_full", f"{dest} already holds {p.capacity} boxes"
    return None


def apply_action(p: RegionProblem, state: dict[str, str], act: PickPlace) -> dict[str, str]:
    """The placement after a legal action."""
    new = dict(state)
    new[act.box] = DONE if act.destination in p.bowl_zone else act.destination
    return new


def validate_problem(p: RegionProblem, actions: list[PickPlace], scoring: Scoring = Scoring.STRICT) -> Verdict:
    """Judge a sequence of actions from the problem's start placement."""
    state = dict(p.start)
    applied = 0
    for i, act in enumerate(actions):
        err = check_action(p, state, act)
        if err is not None:
            if scoring == Scoring.STRICT:
                return Verdict.fail(err[0], f"step {i}: {act.text()}: {err[1]}", step=i,
                                    robot=act.arm if act.arm in p.reach else None)
            continue
        state = apply_action(p, state, act)
        applied += 1
    left = sorted(b for b, z in state.items() if z != DONE)
    if left:
        where = ", ".join(f"{b} in {state[b]}" for b in left)
        return Verdict.fail("goal_not_reached", f"after the plan {len(left)} box(es) are not in their bowls: {where}")
    return Verdict.ok(cost=float(len(actions) if scoring == Scoring.STRICT else applied))
