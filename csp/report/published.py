"""The published success rates of Code-as-Symbolic-Planner, as data, keyed by our task and method names.

Source: Y. Chen, Y. Hao, Y. Zhang, C. Fan, "Code-as-Symbolic-Planner: Foundation Model-Based Robot
Planning via Symbolic Code Generation", Table I (GPT-4o) and the per-model averages reported
with it. Percent of samples solved under the paper's own scoring (a sample counts as solved when
either the program's output or the response text passes the ground-truth checker).
"""

from __future__ import annotations

from pydantic import BaseModel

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

# GPT-4o, Table I: task -> one value per entry of METHODS.
_TABLE_I: dict[str, tuple[float, ...]] = {
    "boxnet": (74.2, 27.5, 68.3, 76.7, 42.9, 50.7, 70.0, 71.4),
    "blocksworld": (48.2, 0.7, 0.4, 0.0, 0.7, 1.4, 41.4, 39.3),
    "boxlift": (17.6, 6.4, 9.3, 19.6, 6.8, 8.2, 14.3, 13.2),
    "gridworld": (63.6, 20.0, 46.7, 30.8, 17.9, 26.4, 55.0, 58.6),
    "path_racecars": (59.3, 18.6, 37.9, 30.0, 17.1, 20.0, 53.6, 52.1),
    "shape_formation": (41.4, 8.6, 11.4, 37.1, 7.9, 12.9, 7.1, 10.0),
    "path_drones": (62.1, 15.7, 39.3, 45.7, 17.1, 20.7, 47.9, 54.3),
}
# The tasks the paper reports, in its row order (a task's title is its class's `title`).
PAPER_TASKS: tuple[str, ...] = tuple(_TABLE_I)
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


def table_i(task: str, method: str) -> float | None:
    """GPT-4o's published success percent for a task and method, or None when not published."""
    row = _TABLE_I.get(task)
    if row is None or method not in METHODS:
        return None
    return row[METHODS.index(method)]


def average(model: str, method: str) -> float | None:
    """A model's published average success over the seven tasks, or None when not published."""
    if model == "gpt4o":
        return _GPT4O_AVERAGE[METHODS.index(method)] if method in METHODS else None
    return _OTHER_AVERAGES.get(model, {}).get(method)


def all_values() -> list[PublishedValue]:
    """Every published number, as tidy rows."""
    values = [PublishedValue(model="gpt4o", task=task, method=method, success_pct=row[i])
              for task, row in _TABLE_I.items() for i, method in enumerate(METHODS)]
    for model in MODEL_TITLES:
        for method in METHODS:
            pct = average(model, method)
            if pct is not None:
                values.append(PublishedValue(model=model, task=None, method=method, success_pct=pct))
    return values
