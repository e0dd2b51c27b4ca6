"""The report's content, independent of format: sections of text, tables and plots, LLM and oracle apart."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from csp.faults import count_reasons, describe_counts
from csp.provenance import assignment, oracle_roles
from csp.report.aggregate import COUNT_ONCE_RULE, Entry, model_label
from csp.report.load import Run
from csp.report.plots import Plot, plots_for
from csp.report.published import SOURCE
from csp.report.tables import Table, details_table, models_table, published_table, table_one, variants_table
from csp.run.labels import UPPER_BOUND
from csp.tasks.base import Scoring

ORACLE_NOTE = ("In these runs at least one role (task, check or steer) was the oracle: its answers come from the "
               "task's reference solver, so they test the pipeline, not an LLM. They are never LLM results.")
LABEL_NOTE = ("Columns are method labels: a method with every setting that changes its behaviour (e.g. "
              "`csp[use_checker=false]`, or the name of the conf/method entry with exactly those settings, e.g. "
              "`csp_no_checker`; a loaded program adds `program=<optimiser>@<hash>`). Different labels are never "
              "pooled; published numbers are shown only under a label that is exactly the paper's method. Rows are "
              "role assignments: one model when every role had it, else each role's model.")
UPPER_BOUND_NOTE = ("Labels marked upper bound fed the task's own validator verdict to the method in place of "
                    "CheckLLM: they show how far better checking could go and are not methods.")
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
    entries: list[Entry]  # the results counted (one per instance of each cell)
    sections: list[Section]
    with_published: bool
    superseded: list[Entry] = field(default_factory=list)  # results of an instance a later run covered again


def _model_sections(items: list[Entry], plot_dir: Path, *, oracle: bool, with_published: bool) -> list[Section]:
    sections = []
    for model in sorted({e.model for e in items}):
        mine = [e for e in items if e.model == model]
        who = model_label(model, oracle)
        overlay = with_published and not oracle
        sections += [
            Section(f"Model {who}", 3, tables=[
                table_one(mine, Scoring.STRICT, title=f"Table I, strict scoring: success % of {who}", with_published=overlay),
                table_one(mine, Scoring.PAPER, title=f"Table I, paper scoring: success % of {who}", with_published=overlay),
                details_table(mine, title=f"Optimality, tokens and cost: {who}"),
                *([variants_table(mine, Scoring.STRICT, title=f"Plain and mystery prompts, strict scoring: {who}")]
                  if any(e.record.variant != "plain" for e in mine) else [])]),
            Section(f"Figures: {who}", 4, plots=plots_for(mine, plot_dir, who, f"{model}_oracle" if oracle and model != "oracle" else model)),
        ]
    return sections


def _repeat_note(superseded: list[Entry]) -> list[str]:
    """Say so when runs overlap: which results a later run of the same cell replaced."""
    if not superseded:
        return [COUNT_ONCE_RULE]
    return [COUNT_ONCE_RULE, f"{len(superseded)} results repeat an instance evaluated again by a later run of the same "
            "task, method label and role assignment; they are not counted."]


def _fault_note(items: list[Entry]) -> list[str]:
    """How many counted instances were not evaluated (infrastructure faults), how many the model's reply failed."""
    skipped = [e.record for e in items if not e.record.evaluated]
    faulted = [e.record for e in items if e.record.evaluated and e.record.fault is not None]
    lines = []
    if skipped:
        reasons = describe_counts(count_reasons(r.fault.reason if r.fault else "?" for r in skipped))
        lines.append(f"Not evaluated: {len(skipped)} ({reasons}). An infrastructure fault is not a result: these "
                     "instances are left out of every success rate and its instance count; resuming the run tries "
                     "them again.")
    if faulted:
        reasons = describe_counts(count_reasons(r.fault.reason for r in faulted if r.fault))
        lines.append(f"Model faults: {len(faulted)} ({reasons}). The model's own reply ended these instances; "
                     "they are evaluated and failed.")
    return lines


def _run_line(run: Run) -> str:
    """A run as the Runs section lists it: folder, results, method labels, role assignments, program."""
    labels = sorted({r.method_label or r.method for r in run.records})
    roles = sorted({assignment(r.roles) if r.roles else r.model for r in run.records})
    programs = {r.program.describe() for r in run.records if r.program}
    configured = (run.config.get("method") or {}).get("program") if isinstance(run.config.get("method"), dict) else None
    if not programs and configured:
        programs = {f"`{configured}` (provenance not recorded in these results)"}
    skipped = sum(not r.evaluated for r in run.records)
    parts = [f"{len(run.records)} results" + (f" ({skipped} not evaluated)" if skipped else ""),
             "method " + ", ".join(f"`{label}`" for label in labels), "roles " + ", ".join(roles)]
    if run.max_rounds is not None:
        parts.append(f"max_rounds={run.max_rounds}")
    parts += [f"program {p}" for p in sorted(programs)]
    return f"`{run.name}`: {run.path} ({'; '.join(parts)})"


def build_report(runs: list[Run], items: list[Entry], plot_dir: Path, *, with_published: bool,
                 superseded: list[Entry] | None = None) -> Report:
    """Every section: LLM results per role assignment and compared, oracle runs apart, the published reference."""
    superseded = superseded or []
    llm = [e for e in items if not e.is_oracle]
    oracle = [e for e in items if e.is_oracle]
    n_instances = sum(e.record.evaluated for e in items)
    upper = [UPPER_BOUND_NOTE] if any(UPPER_BOUND in e.method for e in items) else []
    sections = [Section("About", 2, text=[
        f"{len(runs)} run folders, {n_instances} instance results counted "
        f"({sum(e.record.evaluated for e in llm)} from LLMs, {sum(e.record.evaluated for e in oracle)} from runs "
        "with an oracle role).", *_fault_note(items), SCORING_NOTE, LABEL_NOTE, *upper,
        *_repeat_note(superseded)])]
    if llm:
        sections.append(Section("LLM results", 2))
        sections += _model_sections(llm, plot_dir, oracle=False, with_published=with_published)
        sections.append(Section("Models compared", 3, tables=[
            models_table(llm, Scoring.STRICT, title="Average success % per model, strict scoring",
                         with_published=with_published),
            models_table(llm, Scoring.PAPER, title="Average success % per model, paper scoring",
                         with_published=with_published)]))
    else:
        sections.append(Section("LLM results", 2, text=["No LLM runs among the inputs."]))
    if oracle:
        who = sorted({f"{e.model}: oracle as {', '.join(oracle_roles(e.record.roles)) or 'every role'}"
                      for e in oracle})
        sections.append(Section("Oracle runs (reference solver, not LLM results)", 2, text=[ORACLE_NOTE, *who]))
        sections += _model_sections(oracle, plot_dir, oracle=True, with_published=False)
    if with_published:
        sections.append(Section("Published reference", 2, text=[
            f"Rows marked published are the paper's numbers, not results of these runs. Source: {SOURCE}."],
            tables=[published_table()]))
    sections.append(Section("Runs", 2, text=[_run_line(run) for run in runs]))
    return Report(title="csp evaluation report", runs=runs, entries=items, sections=sections,
                  with_published=with_published, superseded=superseded)
