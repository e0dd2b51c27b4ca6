"""Drawing shared by the motion tasks: workspace, obstacles (and their margins), goals, robots,
trajectories and the first violation in red; positions at a time t for animations."""

from __future__ import annotations

import shapely
from matplotlib.axes import Axes
from matplotlib.patches import Circle, Rectangle
from matplotlib.patches import Polygon as PolygonPatch

from csp.geometry import position_at
from csp.tasks.base import Verdict
from csp.tasks.motion_rules import MotionInstance, MotionPlan

COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan"]


def _violation(verdict: Verdict | None) -> tuple[str | None, int | None, float | None]:
    """Robot, segment and time of an invalid verdict's violation (None where it has none)."""
    if verdict is None or verdict.valid:
        return None, None, None
    return verdict.robot, verdict.step, verdict.time


def draw(ax: Axes, instance: MotionInstance, plan: MotionPlan | None, verdict: Verdict | None,
         t: float | None) -> None:
    """Draw an instance, and a plan if given, at time t (None: the whole plan)."""
    xmin, ymin, xmax, ymax = instance.workspace
    ax.add_patch(Rectangle((xmin, ymin), xmax - xmin, ymax - ymin, fill=False, lw=1.5, color="black"))
    for name, poly in instance.obstacles.items():
        ax.add_patch(PolygonPatch(poly, closed=True, color="0.45"))
        if instance.clearance > 0:
            ring = shapely.Polygon(poly).buffer(instance.clearance).exterior.coords
            ax.add_patch(PolygonPatch(list(ring), closed=True, fill=False, ls="--", lw=0.7, color="0.3"))
        cx = sum(v[0] for v in poly) / len(poly)
        cy = sum(v[1] for v in poly) / len(poly)
        width = max(v[0] for v in poly) - min(v[0] for v in poly)
        height = max(v[1] for v in poly) - min(v[1] for v in poly)
        # Dark on a pale box, upright along a tall thin obstacle (a wall): a label wider than its obstacle
        # is read whole instead of white letters vanishing on the white floor beside it.
        ax.text(cx, cy, name.replace("obstacle_", "o"), ha="center", va="center", fontsize=6, color="black",
                rotation=90 if height > 2 * width else 0,
                bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "alpha": 0.75, "edgecolor": "none"})
    bad_robot, bad_step, bad_time = _violation(verdict)
    trajs = plan.trajectories if plan is not None else {}
    for k, (name, robot) in enumerate(instance.robots.items()):
        colour = COLOURS[k % len(COLOURS)]
        gx0, gy0, gx1, gy1 = robot.goal
        ax.add_patch(Rectangle((gx0, gy0), gx1 - gx0, gy1 - gy0, color=colour, alpha=0.25))
        ax.text(gx1, gy1, name, fontsize=6, color=colour, ha="right", va="bottom")
        traj = trajs.get(name) or []
        if traj:
            xs, ys = [w[0] for w in traj], [w[1] for w in traj]
            ax.plot(xs, ys, "-", color=colour, lw=1.2, marker=".", ms=3)
            if name == bad_robot and bad_step is not None and bad_step + 1 < len(traj):
                a, b = traj[bad_step], traj[bad_step + 1]
                ax.plot([a[0], b[0]], [a[1], b[1]], "-", color="red", lw=3)
        pos = (robot.start[0], robot.start[1]) if not traj else position_at(traj, t if t is not None else 0.0)
        ax.add_patch(Circle(pos, robot.radius, color=colour, alpha=0.9 if t is not None or not traj else 0.5))
        if traj and t is None:
            ax.add_patch(Circle(traj[-1][:2], robot.radius, fill=False, color=colour))
        if name == bad_robot and bad_time is not None and traj:
            where = position_at(traj, bad_time)
            ax.add_patch(Circle(where, robot.radius, fill=False, color="red", lw=2))
    title = f"{instance.task} {instance.id}"
    if verdict is not None:
        title += f": {'valid' if verdict.valid else verdict.code}"
    if t is not None:
        title += f"  t = {t:.2f} s"
    ax.set_title(title, fontsize=9, color="red" if verdict is not None and not verdict.valid else "black")
    if verdict is not None and not verdict.valid:
        ax.text(xmin, ymin - 0.04 * (ymax - ymin), verdict.message, fontsize=7, color="red", va="top")
    ax.set_xlim(xmin - 0.3, xmax + 0.3)
    ax.set_ylim(ymin - 0.3, ymax + 0.3)
    ax.set_aspect("equal")


def duration(instance: MotionInstance, plan: MotionPlan | None) -> float:
    """Time until the last robot stops."""
    if plan is None or not plan.trajectories:
        return 0.0
    return max((traj[-1][2] for traj in plan.trajectories.values() if traj), default=0.0)
