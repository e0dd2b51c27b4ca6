"""Drawing of a BoxNet-v2 instance: the cell grid, goal cells and the boxes' cells at state t of a plan."""

from __future__ import annotations

from matplotlib.axes import Axes
from matplotlib.patches import Rectangle

from csp.tasks.base import Verdict
from csp.tasks.boxnet_v2.task import BoxnetV2Instance, BoxnetV2Plan, parse_cell

SECONDS_PER_STATE = 1.0


def duration(instance: BoxnetV2Instance, plan: BoxnetV2Plan | None) -> float:
    return SECONDS_PER_STATE * max(len(plan.states) - 1, 0) if plan else 0.0


def _xy(rc: tuple[int, int]) -> tuple[float, float]:
    return rc[1] + 0.5, -(rc[0] + 0.5)  # C1,1 top left


def draw(ax: Axes, instance: BoxnetV2Instance, plan: BoxnetV2Plan | None, verdict: Verdict | None,
         t: float | None) -> None:
    """Draw the grid, each box's goal (label) and its cell in the chosen state (the last when t is None)."""
    for r in range(instance.rows):
        for c in range(instance.cols):
            x, y = _xy((r, c))
            ax.add_patch(Rectangle((x - 0.5, y - 0.5), 1, 1, facecolor="white", edgecolor="#999999"))
            ax.text(x, y + 0.38, f"C{r + 1},{c + 1}", ha="center", va="center", fontsize=6, color="#777777")
    for box, cell in instance.goal.items():
        x, y = _xy(parse_cell(cell, instance.rows, instance.cols) or (0, 0))
        ax.text(x, y - 0.35, f"goal {box}", ha="center", va="center", fontsize=6, color="#2a8a2a")
    where = dict(instance.initial)
    if plan is not None and plan.states:
        index = len(plan.states) - 1 if t is None else min(int(t / SECONDS_PER_STATE), len(plan.states) - 1)
        where.update({b: c for b, c in plan.states[index] if b in where and isinstance(c, str)})
    stacked: dict[tuple[int, int], int] = {}
    for box, cell in where.items():
        rc = parse_cell(cell, instance.rows, instance.cols)
        if rc is None:
            continue
        x, y = _xy(rc)
        k = stacked.get(rc, 0)
        stacked[rc] = k + 1
        ax.text(x, y + 0.12 - 0.2 * k, box, ha="center", va="center", fontsize=8,
                bbox={"boxstyle": "round", "facecolor": "#f2c14e", "edgecolor": "#a07800"})
    title = f"{instance.task} {instance.id}"
    if verdict is not None:
        title += f" - {verdict.code}" + (f" at state {verdict.step}" if verdict.step is not None else "")
    ax.set_title(title)
    ax.set_xlim(0, instance.cols)
    ax.set_ylim(-instance.rows, 0)
    ax.set_aspect("equal")
    ax.axis("off")
