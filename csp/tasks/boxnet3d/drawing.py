"""Top view of a BoxNet-3D instance: zones, arm bases, bowls and boxes after the actions due at time t.

One action per second. Boxes put on a border take its first free drop slot, as the simulator does;
the PyBullet frames themselves come from `python -m csp.tasks.boxnet3d.sim ID --frames DIR`.
"""

from __future__ import annotations

import math

from matplotlib.patches import Circle, Rectangle

from csp.tasks.base import Verdict
from csp.tasks.boxnet3d.models import Boxnet3dInstance, Boxnet3dPlan
from csp.tasks.boxnet3d.rules import apply_action, check_action, problem_of
from csp.tasks.boxnet3d.sim import layout

SECONDS_PER_ACTION = 1.0


def duration(instance: Boxnet3dInstance, plan: Boxnet3dPlan | None) -> float:
    return SECONDS_PER_ACTION * (len(plan.actions) if plan else 0)


def positions_at(instance: Boxnet3dInstance, plan: Boxnet3dPlan | None, t: float | None):
    """Box centres after the legal prefix of actions due by t (all when t is None), and the step stopped at."""
    pos = {n: list(b.position) for n, b in instance.boxes.items()}
    if plan is None:
        return pos, None
    p = problem_of(instance)
    state = dict(p.start)
    due = len(plan.actions) if t is None else min(len(plan.actions), int(t // SECONDS_PER_ACTION))
    for i, act in enumerate(plan.actions[:due]):
        if check_action(p, state, act) is not None:
            return pos, i
        state = apply_action(p, state, act)
        if act.destination in instance.bowls:
            pos[act.box] = list(instance.bowls[act.destination].center)
        else:
            others = [v for n, v in pos.items() if n != act.box]
            slots = layout.border_slots(instance.zones[act.destination].rect)
            pos[act.box] = list(next((s for s in slots if all(math.dist(s, o) > 0.06 for o in others)), slots[0]))
    return pos, None


def draw(ax, instance: Boxnet3dInstance, plan: Boxnet3dPlan | None, verdict: Verdict | None, t: float | None) -> None:
    for name, zone in instance.zones.items():
        r = zone.rect
        face = "#8c8c94" if zone.kind == "border" else "#e4e4e4"
        ax.add_patch(Rectangle((r[0], r[1]), r[2] - r[0], r[3] - r[1], facecolor=face, edgecolor="white"))
        ax.text((r[0] + r[2]) / 2, r[3] + 0.015, name.replace("border_", "b").replace("region_", "r"),
                ha="center", va="bottom", fontsize=7)
    bad_arm = verdict.robot if verdict is not None and not verdict.valid else None  # the arm that broke a rule
    for name, arm in instance.arms.items():
        colour = "red" if name == bad_arm else "#505055"
        ax.add_patch(Circle((arm.base[0], arm.base[1]), 0.05, color=colour))
        ax.text(arm.base[0], arm.base[1] - 0.08, name, ha="center", va="top", fontsize=7, color=colour)
    for bowl in instance.bowls.values():
        ax.add_patch(Circle((bowl.center[0], bowl.center[1]), bowl.radius, color=layout.COLORS[bowl.color], alpha=0.45))
    pos, stopped = positions_at(instance, plan, t)
    h = instance.box_size / 2
    for name, box in instance.boxes.items():
        x, y = pos[name]
        ax.add_patch(Rectangle((x - h, y - h), 2 * h, 2 * h, color=layout.COLORS[box.color], ec="black", lw=0.6))
    x0, y0, x1, y1 = layout.table_extent(len(instance.arms))
    ax.set_xlim(x0 - 0.05, x1 + 0.05)
    ax.set_ylim(layout.BASE_Y - 0.15, y1 + 0.08)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    title = f"boxnet3d {instance.id}: {len(instance.arms)} arms, {len(instance.boxes)} boxes"
    if plan is not None:
        done = len(plan.actions) if t is None else min(len(plan.actions), int(t // SECONDS_PER_ACTION))
        title += f", action {done}/{len(plan.actions)}"
    if stopped is not None and verdict is not None and not verdict.valid:
        title += f"; stopped at step {stopped}: {verdict.code}"
    elif verdict is not None:
        title += f" ({verdict.code})"
    ax.set_title(title, fontsize=9)
