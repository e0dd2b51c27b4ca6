"""Drawing of a Gridworld instance and walk: obstacles, goals, start, the path and its first violation."""

from __future__ import annotations

from matplotlib.axes import Axes
from matplotlib.patches import Rectangle

from csp.tasks.base import Verdict
from csp.tasks.gridworld.task import GridworldInstance, GridworldPlan, parse_cell

SECONDS_PER_MOVE = 1.0


def _xy(rc: tuple[int, int]) -> tuple[float, float]:
    # Row 1 is drawn at the top, as the prompt says (C1,1 is the top-left cell).
    return rc[1] - 0.5, -(rc[0] - 0.5)


def duration(instance: GridworldInstance, plan: GridworldPlan | None) -> float:
    return SECONDS_PER_MOVE * max(len(plan.cells) - 1, 0) if plan else 0.0


def draw(ax: Axes, instance: GridworldInstance, plan: GridworldPlan | None, verdict: Verdict | None,
         t: float | None) -> None:
    """Draw the grid; with a plan, the walk up to time t (all of it when t is None)."""
    for r in range(1, instance.rows + 1):
        for c in range(1, instance.cols + 1):
            name = f"C{r},{c}"
            colour = "#333333" if name in instance.obstacles else ("#b6e3b6" if name in instance.goals else "white")
            x, y = _xy((r, c))
            ax.add_patch(Rectangle((x - 0.5, y - 0.5), 1, 1, facecolor=colour, edgecolor="#999999"))
            ax.text(x, y + 0.35, name, ha="center", va="center", fontsize=6, color="#777777")
    sx, sy = _xy(parse_cell(instance.start) or (1, 1))
    ax.plot(sx, sy, marker="s", markersize=14, color="#4a7bd0", alpha=0.5, zorder=2)
    title = f"{instance.task} {instance.id}: {len(instance.goals)} goals"
    if plan is not None:
        points = [_xy(rc) for rc in map(parse_cell, plan.cells) if rc is not None]
        shown = points if t is None else points[: int(t / SECONDS_PER_MOVE) + 1]
        if shown:
            ax.plot([p[0] for p in shown], [p[1] for p in shown], color="#d07a1f", linewidth=2.5, zorder=3)
            ax.plot(*shown[-1], marker="o", markersize=12, color="#d07a1f", zorder=4)
        if verdict is not None:
            title += f" - {verdict.code}"
            bad = verdict.step
            if not verdict.valid and bad is not None and bad < len(plan.cells):
                rc = parse_cell(plan.cells[bad])
                if rc is not None:
                    ax.plot(*_xy(rc), marker="X", markersize=18, color="#d02020", zorder=5)
    ax.set_title(title)
    ax.set_xlim(0, instance.cols)
    ax.set_ylim(-instance.rows, 0)
    ax.set_aspect("equal")
    ax.axis("off")
