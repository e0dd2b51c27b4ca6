"""Pictures of instances and plans: `render(task, instance, answer, out)` to PNG, or a GIF over time.

A family that can be drawn declares its drawing module (`offers.drawing` on its task class, a
`csp.tasks.offers.Drawing`): `draw(ax, instance, plan, verdict, t)` (plan and verdict may be None; t is
a time in seconds or None for the whole plan) and `duration(instance, plan) -> float` for animations.
"""

from __future__ import annotations

from pathlib import Path

from csp.tasks.base import Instance, ParseError, Scoring, get_task
from csp.tasks.offers import Drawing


def drawer(task_name: str) -> Drawing:
    """The drawing module of a task, with a one-line error when the task cannot be drawn."""
    load = get_task(task_name).offers.drawing
    if load is None:
        raise ValueError(f"task {task_name!r} has no renderer")
    return load()


# What matplotlib writes a still picture as, by the output's suffix; `.gif` is the animation.
STILL_FORMATS = (".png", ".svg", ".pdf", ".jpg", ".jpeg")


class RenderError(ValueError):
    """An answer that cannot be drawn, or an output name that does not fit the picture; one line."""


class UnreadableAnswer(RenderError):
    """The answer does not parse as a plan of the task: there is no plan to draw."""


def output_kind(out: Path, gif: bool) -> bool:
    """Whether `out` is to be an animation: a `.gif` name is one; `--gif` under another name is refused."""
    suffix = out.suffix.lower()
    if gif and suffix != ".gif":
        raise RenderError(f"--gif writes an animated GIF: name the output {out.with_suffix('.gif')}")
    if suffix != ".gif" and suffix not in STILL_FORMATS:
        raise RenderError(f"cannot write a picture named {out}: use one of {', '.join(STILL_FORMATS)} or .gif")
    return suffix == ".gif"


def render(task_name: str, instance: Instance, answer: str | None, out: Path, gif: bool = False,
           frames: int = 60) -> Path:
    """Draw `instance` (and the plan in `answer`, first violation marked) to `out` (PNG or GIF)."""
    out = Path(out)
    gif = output_kind(out, gif)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    task = get_task(task_name)
    module = drawer(task_name)
    plan = verdict = None
    if answer is not None:
        parsed = task.parse(answer)
        if isinstance(parsed, ParseError):  # drawing the instance alone would pass for a drawing of the plan
            raise UnreadableAnswer(f"the answer is not a {task_name} plan ({parsed.code}: {parsed.message})")
        plan = parsed
        verdict = task.check(instance, answer, Scoring.STRICT)
    out.parent.mkdir(parents=True, exist_ok=True)
    if not gif:
        fig, ax = plt.subplots(figsize=(9, 6), dpi=110)
        module.draw(ax, instance, plan, verdict, None)
        fig.savefig(out, bbox_inches="tight")
        plt.close(fig)
        return out
    from PIL import Image

    end = module.duration(instance, plan) if plan is not None else 0.0
    images = []
    for k in range(frames):
        t = end * k / max(frames - 1, 1)
        fig, ax = plt.subplots(figsize=(7.5, 5), dpi=80)
        module.draw(ax, instance, plan, verdict, t)
        canvas = fig.canvas
        assert isinstance(canvas, FigureCanvasAgg)  # the Agg backend chosen above
        canvas.draw()
        images.append(Image.frombuffer("RGBA", canvas.get_width_height(), canvas.buffer_rgba()).convert("RGB"))
        plt.close(fig)
    images[0].save(out, save_all=True, append_images=images[1:], duration=100, loop=0)
    return out
