"""The report's content, independent of format: sections of text, tables and plots, LLM and oracle apart."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from csp.report.aggregate import Entry, model_label
from csp.report.load import Run
from csp.report.plots import Plot, plots_for
from csp.report.published import SOURCE
from csp.report.tables import Table, details_table, models_table, published_table, table_one

ORACLE_NOTE = ("These runs used the oracle model: every answer comes from the task's reference solver, so they "
               "test the pipeline, not an LLM. They are never LLM results.")
SCORING_NOTE = ("Strict: the one final answer the method returned passes the validator. Paper: solved when the "
                "program output or the response text passes (how the paper counted).")


@dataclass
class Section:
    title: str
    level: int
    text: list[str] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    plots: list[Plot] = field(default_factory=list)


@dataclass
class Report:
    title: str
    runs: list[Run]
    entries: list[Entry]
    sections: list[Section]
    with_published: bool


def _model_sections(items: list[Entry], plot_dir: Path, *, oracle: bool, with_published: bool) -> list[Section]:
    sections = []
    for model in sorted({e.model for e in items}):
        mine = [e for e in items if e.model == model]
        who = model_label(model, oracle)
        overlay = with_published and not oracle
        sections += [
            Section(f"Model {who}", 3, tables=[
                table_one(mine, "strict", title=f"Table I, strict scoring: success % of {who}", with_published=overlay),
                table_one(mine, "paper", title=f"Table I, paper scoring: success % of {who}", with_published=overlay),
                details_table(mine, title=f"Optimality, tokens and cost: {who}")]),
            Section(f"Figures: {who}", 4, plots=plots_for(mine, plot_dir, who, f"{model}_oracle" if oracle and model != "oracle" else model)),
        ]
    return sections


def _repeat_note(items: list[Entry]) -> list[str]:
    """Say so when runs overlap: an instance evaluated twice for one cell counts as two samples."""
    seen: set[tuple[str, str, str, bool, str]] = set()
    repeats = 0
    for e in items:
        key = (e.record.task, e.method, e.model, e.is_oracle, e.record.instance_id)
        repeats += key in seen
        seen.add(key)
    if not repeats:
        return []
    return [f"{repeats} results repeat an instance already evaluated for the same task, method and model in "
            "another run; each counts as a separate sample."]


def build_report(runs: list[Run], items: list[Entry], plot_dir: Path, *, with_published: bool) -> Report:
    """Every section: LLM results per model and compared, oracle runs apart, the published reference."""
    llm = [e for e in items if not e.is_oracle]
    oracle = [e for e in items if e.is_oracle]
    n_instances = len(items)
    sections = [Section("About", 2, text=[
        f"{len(runs)} run folders, {n_instances} instance results "
        f"({len(llm)} from LLMs, {len(oracle)} from the oracle).", SCORING_NOTE,
        "Methods run with several `method.max_rounds` values appear once per value.",
        *_repeat_note(items)])]
    if llm:
        sections.append(Section("LLM results", 2))
        sections += _model_sections(llm, plot_dir, oracle=False, with_published=with_published)
        sections.append(Section("Models compared", 3, tables=[
            models_table(llm, "strict", title="Average success % per model, strict scoring",
                         with_published=with_published),
            models_table(llm, "paper", title="Average success % per model, paper scoring",
                         with_published=with_published)]))
    else:
        sections.append(Section("LLM results", 2, text=["No LLM runs among the inputs."]))
    if oracle:
        sections.append(Section("Oracle runs (reference solver, not LLM results)", 2, text=[ORACLE_NOTE]))
        sections += _model_sections(oracle, plot_dir, oracle=True, with_published=False)
    if with_published:
        sections.append(Section("Published reference", 2, text=[
            f"Rows marked published are the paper's numbers, not results of these runs. Source: {SOURCE}."],
            tables=[published_table()]))
    sections.append(Section("Runs", 2, text=[
        f"`{run.name}`: {run.path} ({len(run.records)} results"
        f"{', max_rounds=' + str(run.max_rounds) if run.max_rounds is not None else ''})" for run in runs]))
    return Report(title="csp evaluation report", runs=runs, entries=items, sections=sections,
                  with_published=with_published)
