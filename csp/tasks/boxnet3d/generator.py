"""BoxNet3D's generator: the tier's arms in a row with their zones, one bowl per drawn colour in a workspace
region, and one box per colour in a region or on a border (never more than `border_capacity - 2` boxes on
a border, so the reference's capacity never binds)."""

from __future__ import annotations

import random
from typing import Any

from csp.tasks.base import RejectedInstance, TaskSpec
from csp.tasks.boxnet3d.models import (
    Boxnet3dInstance,
    Boxnet3dLimits,
    Boxnet3dTier,
    TableArm,
    TableBowl,
    TableBox,
    ZoneSpec,
)
from csp.tasks.boxnet3d.sim import layout


def generate_instance(spec: TaskSpec, tier: int, seed: int, instance_id: str) -> Boxnet3dInstance:
    """Draw the colours, then a bowl and a box for each; reject a draw that leaves no room for them."""
    params, limits = spec.tier_params(tier, Boxnet3dTier), spec.limits_as(Boxnet3dLimits)
    n_arms, n_boxes = params.arms, params.boxes
    if not 2 <= n_arms or not 1 <= n_boxes <= len(layout.COLORS):
        raise ValueError(f"boxnet3d tier {tier}: need arms >= 2 and 1..{len(layout.COLORS)} boxes")
    rng = random.Random(seed)
    all_zones = layout.zones(n_arms)
    drawn = set(rng.sample(list(layout.COLORS), n_boxes))
    colors = [c for c in layout.COLORS if c in drawn]
    bowls = _place_bowls(rng, all_zones, colors)
    boxes = _place_boxes(rng, all_zones, colors, bowls, limits.border_capacity)
    arms = {a: TableArm(base=base, reach=[z for z, s in all_zones.items() if a in s["arms"]])
            for a, base in layout.arm_bases(n_arms).items()}
    return Boxnet3dInstance(
        id=instance_id, tier=tier, seed=seed, arms=arms,
        zones={z: ZoneSpec(kind=s["kind"], rect=s["rect"]) for z, s in all_zones.items()},
        boxes=boxes, bowls=bowls, box_size=layout.BOX_SIZE,
        border_capacity=limits.border_capacity,
    )


def _place_bowls(rng: random.Random, all_zones: dict[str, Any], colors: list[str]) -> dict[str, TableBowl]:
    """A bowl per colour, uniformly in a random workspace region's placing band, apart from the others."""
    regions = [z for z, s in all_zones.items() if s["kind"] == "region"]
    bowls: dict[str, TableBowl] = {}
    margin = layout.BOWL_RADIUS + 0.01
    for c in colors:
        for _ in range(200):
            r = all_zones[rng.choice(regions)]["rect"]
            xy = [round(rng.uniform(r[0] + margin, r[2] - margin), 3),
                  round(rng.uniform(layout.PLACE_Y[0] + margin, layout.PLACE_Y[1] - margin), 3)]
            if all(_dist(xy, b.center) >= 2 * layout.BOWL_RADIUS + 0.03 for b in bowls.values()):
                bowls[f"bowl_{c}"] = TableBowl(color=c, center=xy, radius=layout.BOWL_RADIUS)
                break
        else:
            raise RejectedInstance("no room for the bowls")
    return bowls


def _place_boxes(rng: random.Random, all_zones: dict[str, Any], colors: list[str], bowls: dict[str, TableBowl],
                 border_capacity: int) -> dict[str, TableBox]:
    """A box per colour in a random zone (on a free slot of a border that keeps room to spare), apart from
    the other boxes and clear of the bowls."""
    boxes: dict[str, TableBox] = {}
    used_slots: set[tuple[float, float]] = set()
    half = layout.BOX_SIZE / 2 + 0.01
    for c in colors:
        for _ in range(200):
            zname = rng.choice(list(all_zones))
            r = all_zones[zname]["rect"]
            if all_zones[zname]["kind"] == "border":
                free = [s for s in layout.border_slots(r) if s not in used_slots]
                if len(layout.border_slots(r)) - len(free) >= border_capacity - 2:
                    continue
                slot = rng.choice(free)
                xy = [round(slot[0] + rng.uniform(-0.01, 0.01), 3), round(slot[1], 3)]
            else:
                slot = None
                xy = [round(rng.uniform(r[0] + half, r[2] - half), 3),
                      round(rng.uniform(layout.PLACE_Y[0] + half, layout.PLACE_Y[1] - half), 3)]
            if any(_dist(xy, b.position) < 0.09 for b in boxes.values()):
                continue
            if any(_dist(xy, b.center) < layout.BOWL_RADIUS + 0.045 for b in bowls.values()):
                continue
            if slot is not None:
                used_slots.add(slot)
            boxes[f"box_{c}"] = TableBox(color=c, position=xy)
            break
        else:
            raise RejectedInstance("no room for the boxes")
    return boxes


def _dist(a: list[float], b: list[float]) -> float:
    return ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5
