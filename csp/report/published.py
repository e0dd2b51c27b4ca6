"""The published success rates of Code-as-Symbolic-Planner, keyed by our task and method names.

Each family declares its own row of Table I (`offers.published_figures` on its task class); the per-model
averages, which belong to no family, are data here.

Source: Y. Chen, Y. Hao, Y. Zhang, C. Fan, "Code-as-Symbolic-Planner: Foundation Model-Based Robot
Planning via Symbolic Code Generation", Table I (GPT-4o) and the per-model averages reported
with it. Percent of samples solved under the paper's own scoring (a sample counts as solved when
either the program's output or the response text passes the ground-truth checker).
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

from pydantic import BaseModel

if TYPE_CHECKING:
    from csp.tasks.base import PublishedFigures

SOURCE = ("Chen, Hao, Zhang, Fan: Code-as-Symbolic-Planner: Foundation Model-Based Robot Planning "
          "via Symbolic Code Generation (Table I and per-model averages)")

# Our method names in the paper's column order.
METHODS: tuple[str, ...] = ("csp", "only_question", "code_answer", "code_interpreter", "saycan", "hmas2",
                            "csp_no_complexity", "csp_no_checker")
METHOD_TITLES: dict[str, str] = {
    "csp": "CSP", "only_question": "OnlyQ", "code_answer": "CodeAns", "code_interpreter": "CodeInterp",
    "saycan": "SayCan", "hmas2": "HMAS-2", "csp_no_complexity": "-SCC", "csp_no_checker": "-Check",
}

# Our model config ids for the models the paper evaluated.
MODEL_TITLES: dict[str, str] = {"gpt4o": "GPT-4o", "claude35": "Claude-3.5-Sonnet", "mistral_large": "Mistral-Large"}

# GPT-4o, Table I: each family declares its own row (`offers.published_figures` on its task class).
_GPT4O_AVERAGE: tuple[float, ...] = (52.3, 13.9, 30.5, 34.3, 15.8, 20.0, 41.3, 42.7)

# Averages over the seven tasks for the other models (only these methods were reported).
_OTHER_AVERAGES: dict[str, dict[str, float]] = {
    "claude35": {"csp": 63.9, "only_question": 26.6, "code_answer": 28.8},
    "mistral_large": {"csp": 46.0, "only_question": 15.6, "code_answer": 26.9},
}


class PublishedValue(BaseModel):
    """One published success rate."""

    model: str
    task: str | None  # None for an average over the seven tasks
    method: str
    success_pct: float


@functools.cache
def _table_i() -> dict[str, PublishedFigures]:
    """Each built-in task's declared row of Table I, in the paper's row order."""
    from csp.tasks.base import get_task, task_names

    rows = {name: figures for name in task_names() if (figures := get_task(name).offers.published_figures) is not None}
    return dict(sorted(rows.items(), key=lambda item: item[1].row))


def paper_tasks() -> tuple[str, ...]:
    """The tasks the paper reports, in its row order (a task's title is its class's `title`)."""
    return tuple(_table_i())


def table_i(task: str, method: str) -> float | None:
    """GPT-4o's published success percent for a task and method, or None when not published."""
    figures = _table_i().get(task)
    if figures is None or method not in METHODS:
        return None
    return figures.success_pct.get(method)


def average(model: str, method: str) -> float | None:
    """A model's published average success over the seven tasks, or None when not published."""
    if model == "gpt4o":
        return _GPT4O_AVERAGE[METHODS.index(method)] if method in METHODS else None
    return _OTHER_AVERAGES.get(model, {}).get(method)


def all_values() -> list[PublishedValue]:
    """Every published number, as tidy rows."""
    values = [PublishedValue(model="gpt4o", task=task, method=method, success_pct=figures.success_pct[method])
              for task, figures in _table_i().items() for method in METHODS]
    for model in MODEL_TITLES:
        for method in METHODS:
            pct = average(model, method)
            if pct is not None:
                values.append(PublishedValue(model=model, task=None, method=method, success_pct=pct))
    return values
