"""Drawing of Blocksworld stacks: the state after the moves played up to time t, goal beside it."""

from __future__ import annotations

from typing import Any

from csp.tasks.base import IllegalAction, Verdict
from csp.tasks.blocksworld.models import BlocksworldInstance, BlocksworldPlan, Stacks
from csp.tasks.blocksworld.rules import apply_move

SECONDS_PER_MOVE = 1.0


def duration(instance: BlocksworldInstance, plan: BlocksworldPlan | None) -> float:
    """One second per move."""
    return SECONDS_PER_MOVE * len(plan.moves) if plan is not None else 0.0


def _played(instance: BlocksworldInstance, plan: BlocksworldPlan | None, t: float | None) -> tuple[Stacks, int, str]:
    """State after the moves due by t (all when t is None), moves played, and the first illegal move's rule."""
    state: Stacks = tuple(tuple(s) for s in instance.initial)
    if plan is None:
        return state, 0, ""
    due = len(plan.moves) if t is None else min(len(plan.moves), int(t / SECONDS_PER_MOVE + 1e-9))
    blocks = set(instance.blocks())
    for k, move in enumerate(plan.moves[:due]):
        try:
            state = apply_move(state, move, blocks)
        except IllegalAction as err:
            return state, k, f"move {k + 1}: {err.code}"
    return state, due, ""


def _draw_stacks(ax: Any, stacks: Stacks, x0: float, goal: Stacks) -> None:
    for s, stack in enumerate(stacks):
        x = x0 + s * 1.4
        ax.plot([x - 0.6, x + 0.6], [0, 0], color="black", lw=2)
        ax.text(x, -0.45, f"stack{s + 1}", ha="center", va="center", fontsize=8)
        for h, block in enumerate(stack):
            placed = h < len(goal[s]) and goal[s][: h + 1] == stack[: h + 1]
            ax.add_patch(_box(x - 0.5, h, "#8fd18f" if placed else "#f2c57c"))
            ax.text(x, h + 0.5, block, ha="center", va="center", fontsize=11, weight="bold")


def _box(x: float, y: float, colour: str) -> Any:
    from matplotlib.patches import Rectangle

    return Rectangle((x, y + 0.04), 1.0, 0.92, facecolor=colour, edgecolor="black")


def draw(ax: Any, instance: BlocksworldInstance, plan: BlocksworldPlan | None, verdict: Verdict | None,
         t: float | None) -> None:
    """Current stacks on the left (green: in final position), goal stacks on the right."""
    goal = instance.goal_stacks()
    state, played, problem = _played(instance, plan, t)
    n = instance.n_stacks
    _draw_stacks(ax, state, 0.0, goal)
    gap = n * 1.4 + 1.0
    _draw_stacks(ax, goal, gap, goal)
    height = max(len(instance.blocks()), 3)
    ax.text((n - 1) * 0.7, height + 0.6, f"after {played} moves", ha="center", fontsize=10)
    ax.text(gap + (n - 1) * 0.7, height + 0.6, "goal", ha="center", fontsize=10)
    title = f"blocksworld {instance.id}"
    if verdict is not None:
        title += f": {verdict.code}" + (f" ({problem})" if problem else "")
    ax.set_title(title)
    ax.set_xlim(-1.0, gap + n * 1.4)
    ax.set_ylim(-1.0, height + 1.2)
    ax.set_aspect("equal")
    ax.axis("off")
