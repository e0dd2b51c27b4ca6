"""The report's tables: the paper's Table I per model, per-model averages, and cost/optimality details."""

from __future__ import annotations

from dataclasses import dataclass, field

from csp.report import published as pub
from csp.report.aggregate import Entry, Stats, group, method_order, stats, task_order, without_prompt_variant
from csp.tasks.base import Scoring


@dataclass
class TableRow:
    """One row: its label first; published rows are reference numbers, not our results."""

    cells: list[str]
    published: bool = False


@dataclass
class Table:
    title: str
    columns: list[str]
    rows: list[TableRow] = field(default_factory=list)
    note: str = ""


NOT_EVALUATED_NOTE = ("Not evaluated: instances an infrastructure fault ended (connection, timeout, server error, "
                      "rate limit, key, quota...). They are not results: they are left out of every percentage and "
                      "its instance count, and a resumed run tries them again.")


def percent_cell(s: Stats, scoring: Scoring) -> str:
    """`50.0 (2/4)` over the evaluated results; `; 1 not evaluated` when infrastructure faults ended some."""
    solved = s.solved_strict if scoring == Scoring.STRICT else s.solved_paper
    pct = s.pct_strict if scoring == Scoring.STRICT else s.pct_paper
    skipped = f"; {s.not_evaluated} not evaluated" if s.not_evaluated else ""
    if not s.n:  # every instance of the cell met an infrastructure fault: no percentage to give
        return f"- ({s.not_evaluated} not evaluated)" if s.not_evaluated else "-"
    return f"{pct:.1f} ({solved}/{s.n}{skipped})"


def _fmt(value: float | None, digits: int) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _pct(s: Stats, scoring: Scoring) -> float:
    return s.pct_strict if scoring == Scoring.STRICT else s.pct_paper


def table_one(items: list[Entry], scoring: Scoring, *, title: str, with_published: bool) -> Table:
    """Rows task (then the average over tasks), columns method, cells success percent (solved/n)."""
    methods = method_order(e.method for e in items)
    tasks = task_order(e.record.task for e in items)
    cells = {k: stats(v) for k, v in group(items, lambda e: (e.record.task, e.method)).items()}
    table = Table(title=title, columns=["task", *methods],
                  note="Average: mean of the per-task percentages over the tasks the method was run on. "
                       + NOT_EVALUATED_NOTE)
    for task in tasks:
        table.rows.append(TableRow([task, *(percent_cell(cells[(task, m)], scoring) if (task, m) in cells else "-"
                                            for m in methods)]))
        if with_published and task in pub.paper_tasks():
            table.rows.append(TableRow([f"{task}: published GPT-4o", *(
                _fmt(pub.table_i(task, m.split(" (", 1)[0]), 1) for m in methods)], published=True))
    averages = []
    for m in methods:
        pcts = [_pct(cells[(t, m)], scoring) for t in tasks if (t, m) in cells and cells[(t, m)].n]
        averages.append(f"{sum(pcts) / len(pcts):.1f} ({len(pcts)} tasks)" if pcts else "-")
    table.rows.append(TableRow(["average", *averages]))
    if with_published:
        table.rows.append(TableRow(["average: published GPT-4o (7 tasks)", *(
            _fmt(pub.average("gpt4o", m.split(" (", 1)[0]), 1) for m in methods)], published=True))
    return table


def models_table(items: list[Entry], scoring: Scoring, *, title: str, with_published: bool) -> Table:
    """Rows model, columns method, cells the mean over tasks of the per-task success percent."""
    methods = method_order(e.method for e in items)
    cells = {k: stats(v) for k, v in group(items, lambda e: (e.model, e.method, e.record.task)).items()}
    models = sorted({e.model for e in items})
    table = Table(title=title, columns=["model", *methods],
                  note="Each cell averages the per-task percentages over the tasks run (their number in brackets); "
                       "averages over different task sets are not comparable. A task none of whose instances was "
                       "evaluated (infrastructure faults only) is not among them.")
    for model in models:
        row = [model]
        for m in methods:
            pcts = [_pct(s, scoring) for (mo, me, _t), s in cells.items() if mo == model and me == m and s.n]
            row.append(f"{sum(pcts) / len(pcts):.1f} ({len(pcts)} tasks)" if pcts else "-")
        table.rows.append(TableRow(row))
    if with_published:
        for model, model_title in pub.MODEL_TITLES.items():
            values = [pub.average(model, m.split(" (", 1)[0]) for m in methods]
            if any(v is not None for v in values):
                table.rows.append(TableRow([f"{model} ({model_title}): published, 7 tasks",
                                            *(_fmt(v, 1) for v in values)], published=True))
    return table


def details_table(items: list[Entry], *, title: str) -> Table:
    """Per task and method: success, faults, mean optimality ratio among strict successes, tokens and cost per solve."""
    table = Table(title=title, columns=["task", "method", "evaluated", "strict %", "paper %", "faults", "truncated",
                                        "not evaluated", "mean ratio (n)", "tokens / solved", "cost / solved ($)",
                                        "LM calls", "cached calls (first cost $)"],
                  note="Evaluated: the instances with a result, the denominator of the percentages. Faults: evaluated "
                       "instances the model's own reply failed (truncated at the output limit, unparseable, "
                       "refused, longer than the context; `unclassified` for older results' errors), by reason; "
                       "truncated counts those cut at the output limit. " + NOT_EVALUATED_NOTE + " "
                       "Ratio: plan cost over the reference cost (1.0 is optimal). Per solved: totals over all "
                       "instances (not evaluated ones included: their calls were made) divided by the strict "
                       "successes. Cost is real spend: calls DSPy's cache answered cost nothing and are counted "
                       "apart, with what they cost when first made.")
    groups = group(items, lambda e: (e.record.task, e.method))
    for task in task_order(t for t, _ in groups):
        for method in method_order(m for t, m in groups if t == task):
            s = stats(groups[(task, method)])
            ratio = f"{s.mean_ratio:.3f} ({s.ratio_n})" if s.mean_ratio is not None else "-"
            strict, paper = (f"{s.pct_strict:.1f}", f"{s.pct_paper:.1f}") if s.n else ("-", "-")
            table.rows.append(TableRow([task, method, str(s.n), strict, paper, s.faults_cell(), str(s.truncated),
                                        s.not_evaluated_cell(), ratio, _fmt(s.tokens_per_solved, 0),
                                        _fmt(s.cost_per_solved, 4), str(s.lm_calls),
                                        f"{s.cached_calls} ({s.cached_cost_usd:.4f})"]))
    return table


def variants_table(items: list[Entry], scoring: Scoring, *, title: str) -> Table:
    """Per task and method: success under the plain prompt beside the mystery prompt, and the difference."""
    table = Table(title=title, columns=["task", "method", "plain", "mystery", "mystery - plain (points)"],
                  note="Mystery: the same instances with entities, actions and predicates renamed to nonsense words "
                       "(csp.variants); the same validator and reference judge both. A fall from plain to mystery "
                       "suggests recall of the well-known task rather than reasoning.")
    groups = {k: stats(v) for k, v in group(items, lambda e: (e.record.task, *without_prompt_variant(e.method))).items()}
    with_mystery = {(t, m) for t, m, v in groups if v == "mystery"}
    for task in task_order(t for t, _ in with_mystery):
        for method in method_order(m for t, m in with_mystery if t == task):
            plain, mystery = groups.get((task, method, "plain")), groups[(task, method, "mystery")]
            gap = _fmt(_pct(mystery, scoring) - _pct(plain, scoring), 1) if plain and plain.n and mystery.n else "-"
            table.rows.append(TableRow([task, method, percent_cell(plain, scoring) if plain else "-",
                                        percent_cell(mystery, scoring), gap]))
    return table


def published_table() -> Table:
    """The published GPT-4o Table I and averages, in our task and method names."""
    table = Table(title="Published results (GPT-4o, Table I; percent solved under the paper's scoring)",
                  columns=["task", *pub.METHODS], note=f"Source: {pub.SOURCE}.")
    for task in pub.paper_tasks():
        table.rows.append(TableRow([f"{task}: published", *(_fmt(pub.table_i(task, m), 1) for m in pub.METHODS)],
                                   published=True))
    for model in pub.MODEL_TITLES:
        table.rows.append(TableRow([f"average {model}: published", *(_fmt(pub.average(model, m), 1)
                                                                     for m in pub.METHODS)], published=True))
    return table
