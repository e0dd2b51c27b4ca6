"""Pictures of instances and plans: `render(task, instance, answer, out)` to PNG, or a GIF over time.

Each task family that can be drawn has a module `csp.report.render.<task>` with
`draw(ax, instance, plan, verdict, t)` (plan and verdict may be None; t is a time in seconds or
None for the whole plan) and `duration(instance, plan) -> float` for animations.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from types import ModuleType

from csp.tasks.base import Instance, ParseError, Scoring, get_task


def drawer(task_name: str) -> ModuleType:
    """The drawing module of a task, with a one-line error when the task cannot be drawn."""
    package = type(get_task(task_name)).__module__.rsplit(".", 1)[0]
    try:
        module = importlib.import_module(f"{package}.drawing")
    except ModuleNotFoundError as exc:
        raise ValueError(f"task {task_name!r} has no renderer") from exc
    if not hasattr(module, "draw"):
        raise ValueError(f"task {task_name!r} has no renderer")
    return module


def render(task_name: str, instance: Instance, answer: str | None, out: Path, gif: bool = False,
           frames: int = 60) -> Path:
    """Draw `instance` (and the plan in `answer`, first violation marked) to `out` (PNG or GIF)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    task = get_task(task_name)
    module = drawer(task_name)
    plan = verdict = None
    if answer is not None:
        parsed = task.parse(answer)
        if not isinstance(parsed, ParseError):
            plan = parsed
            verdict = task.check(instance, answer, Scoring.STRICT)
    out = Path(out)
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
