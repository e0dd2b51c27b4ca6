"""Drawing of a BoxNet instance: the grid of arms, boxes and targets, and the state after t steps of a plan."""

from __future__ import annotations

from matplotlib.axes import Axes
from matplotlib.patches import Circle, Rectangle

from csp.tasks.base import Action, IllegalAction, Verdict
from csp.tasks.boxnet.models import COLOURS, BoxnetInstance, BoxnetPlan, agent_name, square_of
from csp.tasks.boxnet.task import Boxnet

SECONDS_PER_STEP = 1.0
_OFFSET = {"blue": -0.25, "red": 0.0, "green": 0.25}


def duration(instance: BoxnetInstance, plan: BoxnetPlan | None) -> float:
    return SECONDS_PER_STEP * len(plan.steps) if plan else 0.0


def _state_after(instance: BoxnetInstance, plan: BoxnetPlan, steps: int) -> tuple:
    # Replays strict steps; an illegal step freezes the picture at the state before it.
    task = Boxnet()
    state = task.initial_state(instance)
    for pairs in plan.steps[:steps]:
        try:
            state = task.apply_step(instance, state, [Action(robot=k, text=v) for k, v in pairs])
        except IllegalAction:
            break
    return state


def _xy(square: tuple[int, int]) -> tuple[float, float]:
    # Row 0 at the top, x (the row coordinate) growing downwards as in the prompt.
    return square[1] + 0.5, -(square[0] + 0.5)


def draw(ax: Axes, instance: BoxnetInstance, plan: BoxnetPlan | None, verdict: Verdict | None,
         t: float | None) -> None:
    """Draw the grid with targets (rings) and boxes (squares); with a plan, the state at time t (end if None)."""
    for r in range(instance.rows):
        for c in range(instance.cols):
            x, y = _xy((r, c))
            ax.add_patch(Rectangle((x - 0.5, y - 0.5), 1, 1, facecolor="white", edgecolor="#999999"))
            ax.text(x, y + 0.38, f"[{r + 0.5}, {c + 0.5}]", ha="center", va="center", fontsize=6, color="#777777")
    state = Boxnet().initial_state(instance)
    if plan is not None:
        steps = len(plan.steps) if t is None else int(t / SECONDS_PER_STEP)
        state = _state_after(instance, plan, steps)
    colours = [c for c in COLOURS if c in instance.boxes]
    for colour, where in zip(colours, state, strict=True):
        if where is None:
            continue
        target = square_of(instance, instance.targets[colour])
        assert target is not None  # the instance validates that every target is a square's centre
        tx, ty = _xy(target)
        ax.add_patch(Circle((tx + _OFFSET[colour], ty - 0.15), 0.11, fill=False, edgecolor=colour, linewidth=2))
        bx, by = _xy(where)
        ax.add_patch(Rectangle((bx + _OFFSET[colour] - 0.08, by + 0.02), 0.16, 0.16, color=colour))
    if verdict is not None and not verdict.valid and verdict.robot is not None:
        # The arm that broke the rule, found by its name among the grid's arms.
        arm = next(((r, c) for r in range(instance.rows) for c in range(instance.cols)
                    if agent_name((r, c)) == verdict.robot), None)
        if arm is not None:
            arm_x, arm_y = _xy(arm)
            ax.add_patch(Rectangle((arm_x - 0.5, arm_y - 0.5), 1, 1, fill=False, edgecolor="red", linewidth=2.5))
    title = f"{instance.task} {instance.id}"
    if verdict is not None:
        title += f" - {verdict.code}" + (f" at step {verdict.step}" if verdict.step is not None else "")
        title += f" by {verdict.robot}" if not verdict.valid and verdict.robot is not None else ""
    ax.set_title(title)
    ax.set_xlim(0, instance.cols)
    ax.set_ylim(-instance.rows, 0)
    ax.set_aspect("equal")
    ax.axis("off")
