"""The report's figures (PNG): success against tier, success against max rounds, optimality ratios."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the headless backend)
from matplotlib.ticker import MaxNLocator  # noqa: E402

from csp.report.aggregate import Entry, group, method_order, stats, task_order  # noqa: E402


@dataclass
class Plot:
    path: Path
    title: str


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_") or "x"


def _grid(n: int) -> tuple[plt.Figure, list[plt.Axes]]:
    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.6 * rows), squeeze=False, dpi=100)
    flat = list(axes.flat)
    for ax in flat[n:]:
        ax.set_visible(False)
    return fig, flat[:n]


def _integer_ticks(ax: plt.Axes, values: set[int]) -> None:
    """Ticks at whole numbers only (tiers and rounds are counts), also when one value is present."""
    if len(values) <= 12:
        ax.set_xticks(sorted(values))
    else:
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    if len(values) == 1:
        ax.set_xlim(min(values) - 1, min(values) + 1)


# Each method its own marker, drawn hollow and a little smaller than the one before, so methods at the same
# value (several at 100%) stay visible inside one another instead of the last drawn hiding the rest.
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*", "<", ">")


def _dodge(index: int, count: int, width: float = 0.3) -> float:
    """A method's horizontal offset within a tier, so equal values side by side do not sit on one point."""
    return 0.0 if count < 2 else width * (index / (count - 1) - 0.5)


def _legend_below(ax: plt.Axes, entries: int) -> None:
    """The legend under the panel, where it covers no line (the lines fill the panel at 0% and 100%)."""
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=min(entries, 3), frameon=False)


def _save(fig: plt.Figure, path: Path, title: str) -> Plot:
    fig.suptitle(title)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, bbox_inches="tight")  # legends placed outside the axes are kept
    plt.close(fig)
    return Plot(path=path, title=title)


def success_by_tier(items: list[Entry], out: Path, who: str, stem: str) -> Plot:
    """One panel per task: strict success percent per tier, one line per method."""
    tasks = task_order(e.record.task for e in items)
    fig, axes = _grid(len(tasks))
    for ax, task in zip(axes, tasks, strict=True):
        mine = [e for e in items if e.record.task == task]
        methods = method_order(e.method for e in mine)
        for i, method in enumerate(methods):
            by_tier = group((e for e in mine if e.method == method), lambda e: e.record.tier)
            tiers = sorted(by_tier)
            ax.plot([t + _dodge(i, len(methods)) for t in tiers], [stats(by_tier[t]).pct_strict for t in tiers],
                    marker=MARKERS[i % len(MARKERS)], markersize=7 - 3 * i / max(len(methods), 1),
                    markerfacecolor="none", markeredgewidth=1.4, linewidth=1.2, alpha=0.9, label=method)
        ax.set(title=task, xlabel="tier (complexity)", ylabel="success % (strict)", ylim=(-5, 105))
        _integer_ticks(ax, {e.record.tier for e in mine})
        ax.grid(alpha=0.3)
        _legend_below(ax, len(methods))
    return _save(fig, out / f"success_by_tier_{stem}.png", f"Success against tier: {who}")


def rounds_sweeps(items: list[Entry]) -> dict[tuple[str, str], dict[int, list[Entry]]]:
    """(task, method variant) -> max_rounds -> entries, for pairs run with at least two max_rounds values
    (the variant is the method label without max_rounds, so other settings never share a line)."""
    sweeps: dict[tuple[str, str], dict[int, list[Entry]]] = {}
    for key, members in group(items, lambda e: (e.record.task, e.variant or e.method)).items():
        by_rounds = group((e for e in members if e.run.max_rounds is not None), lambda e: e.run.max_rounds)
        if len(by_rounds) >= 2:
            sweeps[key] = by_rounds  # type: ignore[assignment]  # keys are ints: entries without max_rounds are filtered out
    return sweeps


def success_by_rounds(items: list[Entry], out: Path, who: str, stem: str) -> Plot | None:
    """Success percent against method.max_rounds, one line per task and method; None without a sweep."""
    sweeps = rounds_sweeps(items)
    if not sweeps:
        return None
    fig, ax = plt.subplots(figsize=(6.5, 4.2), dpi=100)
    for (task, method), by_rounds in sorted(sweeps.items()):
        xs = sorted(by_rounds)
        line = ax.plot(xs, [stats(by_rounds[x]).pct_strict for x in xs], marker="o", label=f"{task} · {method} strict")
        ax.plot(xs, [stats(by_rounds[x]).pct_paper for x in xs], marker="x", linestyle="--",
                color=line[0].get_color(), label=f"{task} · {method} paper")
    ax.set(xlabel="max rounds", ylabel="success %", ylim=(-5, 105))
    _integer_ticks(ax, {x for by_rounds in sweeps.values() for x in by_rounds})
    ax.grid(alpha=0.3)
    _legend_below(ax, 2 * len(sweeps))
    return _save(fig, out / f"success_by_rounds_{stem}.png", f"Success against max rounds: {who}")


def ratio_distributions(items: list[Entry], out: Path, who: str, stem: str) -> Plot | None:
    """One panel per task: box plots (with points) of the optimality ratio of strict successes per method."""
    with_ratio = [e for e in items if e.record.success_strict and e.record.ratio is not None]
    if not with_ratio:
        return None
    tasks = task_order(e.record.task for e in with_ratio)
    fig, axes = _grid(len(tasks))
    for ax, task in zip(axes, tasks, strict=True):
        mine = [e for e in with_ratio if e.record.task == task]
        methods = method_order(e.method for e in mine)
        data = [[e.record.ratio for e in mine if e.method == m and e.record.ratio is not None] for m in methods]
        ax.boxplot(data, showmeans=True)
        for i, values in enumerate(data, start=1):
            ax.scatter([i] * len(values), values, s=8, alpha=0.5, color="black", zorder=3)
        # Slanted, right-aligned labels: six method labels side by side would run into one another.
        ax.set_xticks(range(1, len(methods) + 1), [f"{m} (n={len(d)})" for m, d in zip(methods, data, strict=True)],
                      fontsize=7, rotation=30, ha="right", rotation_mode="anchor")
        ax.set(title=task, ylabel="cost / reference cost")
        ax.grid(alpha=0.3, axis="y")
    return _save(fig, out / f"ratio_{stem}.png", f"Optimality ratio among strict successes: {who}")


def plots_for(items: list[Entry], out: Path, who: str, stem: str) -> list[Plot]:
    """Every figure for one model's results (`who` titles them, `stem` names their files); instances an
    infrastructure fault ended are not results and are in no figure."""
    stem = slug(stem)
    items = [e for e in items if e.record.evaluated]
    if not items:
        return []
    made = [success_by_tier(items, out, who, stem), success_by_rounds(items, out, who, stem),
            ratio_distributions(items, out, who, stem)]
    return [p for p in made if p is not None]
