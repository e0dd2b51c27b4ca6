"""The report's pictures stay legible with six methods and seven tiers: methods at one value stay apart, the
ratio plot's labels do not run into one another, obstacle labels are read whole, a PDDL page shows static
facts once and each step's changes, and inline code is code, not backticks."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import matplotlib.pyplot as plt
import pytest
from report_fixtures import Inst, write_run

from csp.report import plots
from csp.report.aggregate import entries
from csp.report.facts import fact_changes_html
from csp.report.htmlbase import inline
from csp.report.load import load_runs
from csp.tasks.base import get_task
from csp.tasks.pddl.family import PddlInstance, PddlTask
from csp.tasks.pddl.grounding import apply
from csp.tasks.pddl.prompt import fact
from csp.tasks.store import find_instance, find_instance_of

METHODS = ["csp", "code_answer", "code_interpreter", "only_question", "saycan", "hmas2"]


@pytest.fixture(scope="module")
def six_methods(tmp_path_factory: pytest.TempPathFactory) -> list[plots.Entry]:
    """Six methods over seven tiers, every one at 100% (the case where markers hid one another)."""
    root = tmp_path_factory.mktemp("six")
    for method in METHODS:
        insts = [Inst(f"t{tier}_{k:02d}", tier, True, True, 1.0 + 0.1 * k) for tier in range(1, 8) for k in range(2)]
        write_run(root / method, task="gridworld", method=method, model="gpt4o", insts=insts)
    return entries(load_runs([root]))


@pytest.fixture
def figures(monkeypatch: pytest.MonkeyPatch) -> list[plt.Figure]:
    """The figures the plots draw, kept open instead of closed after saving."""
    kept: list[plt.Figure] = []
    monkeypatch.setattr(plt, "close", kept.append)
    return kept


def test_methods_at_one_value_stay_visible_apart(six_methods, figures, tmp_path: Path) -> None:
    plots.success_by_tier(six_methods, tmp_path, "gpt4o", "gpt4o")
    [ax] = [ax for ax in figures[0].axes if ax.lines]
    lines = ax.get_lines()
    assert len(lines) == len(METHODS) and len({line.get_marker() for line in lines}) == len(METHODS)
    points = [{(float(x), float(y)) for x, y in zip(*line.get_data(), strict=True)} for line in lines]
    assert all(not (a & b) for a, b in itertools.combinations(points, 2)), "two methods share a point"
    legend = ax.get_legend()
    figures[0].canvas.draw()
    assert not legend.get_window_extent().overlaps(ax.get_window_extent()), "the legend covers the lines"


def test_the_ratio_plot_labels_do_not_collide(six_methods, figures, tmp_path: Path) -> None:
    plots.ratio_distributions(six_methods, tmp_path, "gpt4o", "gpt4o")
    figure = figures[0]
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    [ax] = [ax for ax in figure.axes if ax.get_xticklabels()]
    labels = ax.get_xticklabels()
    assert len(labels) == len(METHODS)
    # Slanted labels are parallel strips: neighbours collide unless the strips are further apart (the tick
    # spacing times the sine of the slant) than one line of text is high.
    slant = math.radians(labels[0].get_rotation())
    line_px = labels[0].get_fontsize() * figure.dpi / 72 * 1.2
    anchors = [label.get_window_extent(renderer).x1 for label in labels]
    gaps = [b - a for a, b in itertools.pairwise(anchors)]
    if slant == 0:
        boxes = [label.get_window_extent(renderer) for label in labels]
        assert all(not a.overlaps(b) for a, b in itertools.pairwise(boxes))
    else:
        assert min(gaps) * math.sin(slant) > line_px, (gaps, line_px)


def test_a_wall_label_is_read_whole(figures, tmp_path: Path) -> None:
    from csp.report.render import render

    render("path_drones", find_instance("path_drones", "t3_01"), None, tmp_path / "plan.png")
    figure = figures[0]
    figure.canvas.draw()
    [ax] = figure.axes
    labels = {t.get_text(): t for t in ax.texts}
    wall = labels["wall_upper"]
    assert wall.get_rotation() == 90  # along the wall, not across it
    assert wall.get_color() != "white" and wall.get_bbox_patch() is not None  # dark on a box of its own


@pytest.fixture(scope="module")
def hanoi() -> tuple[PddlTask, PddlInstance]:
    task = get_task("pddl_hanoi")  # smaller(d, x) is static: no move changes it
    assert isinstance(task, PddlTask)
    return task, find_instance_of(PddlInstance, "pddl_hanoi", "t1_00")


def test_pddl_facts_are_static_once_then_each_steps_changes(hanoi) -> None:
    task, instance = hanoi
    answer = instance.reference.answer
    changes = task.plan_facts(instance, answer)
    domain, problem = task.model(instance)
    assert "smaller(d1, d2)" in changes.static and "smaller(d1, d2)" not in changes.initial
    assert set(changes.static) | set(changes.initial) == {fact(a) for a in problem.init}
    plan = task.parse(answer)
    assert len(changes.steps) == len(plan.steps)
    state = frozenset(problem.init)
    for step, action in zip(changes.steps, plan.steps, strict=True):
        after = apply(domain, problem, state, action)
        assert step.added == sorted(fact(a) for a in after - state)
        assert step.deleted == sorted(fact(a) for a in state - after)
        state = after
    html = fact_changes_html(changes)
    assert html.count("smaller(d1, d2)") == 1  # a static fact is shown once, not at every step


def test_pddl_facts_stop_at_the_first_illegal_step(hanoi) -> None:
    task, instance = hanoi
    changes = task.plan_facts(instance, "(move d1 d2 d3)")
    [step] = changes.steps
    assert "illegal" in step.heading and step.note and not step.added and not step.deleted


def test_inline_code_is_code_not_backticks() -> None:
    assert inline("label `csp[max_rounds=1]` & <b>") == "label <code>csp[max_rounds=1]</code> &amp; &lt;b&gt;"
