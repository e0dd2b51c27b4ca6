"""Success, optimality and cost statistics over groups of results, and the labels reports group by."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from pydantic import BaseModel

from csp.report.load import Run
from csp.report.published import METHODS, TASK_TITLES
from csp.results import ResultRecord


@dataclass(frozen=True)
class Entry:
    """One result with the run it came from and the method label it is reported under."""

    run: Run
    record: ResultRecord
    method: str  # the method name, with max_rounds appended when runs of it differ in max_rounds

    @property
    def model(self) -> str:
        return self.record.model

    @property
    def is_oracle(self) -> bool:
        return self.record.is_oracle


class Stats(BaseModel):
    """Aggregates over a set of results; success per solved counts use strict scoring."""

    n: int
    solved_strict: int
    solved_paper: int
    pct_strict: float
    pct_paper: float
    mean_ratio: float | None  # plan cost over reference cost, among strict successes with a ratio
    ratio_n: int
    lm_calls: int
    tokens_in: int
    tokens_out: int
    cost_usd: float
    tokens_per_solved: float | None
    cost_per_solved: float | None
    lm_errors: int

    @classmethod
    def of(cls, records: Iterable[ResultRecord]) -> Stats:
        records = list(records)
        n = len(records)
        strict = sum(r.success_strict for r in records)
        paper = sum(r.success_paper for r in records)
        ratios = [r.ratio for r in records if r.success_strict and r.ratio is not None]
        tokens = sum(r.tokens_in + r.tokens_out for r in records)
        cost = sum(r.cost_usd for r in records)
        return cls(n=n, solved_strict=strict, solved_paper=paper, pct_strict=100 * strict / n if n else 0.0,
                   pct_paper=100 * paper / n if n else 0.0,
                   mean_ratio=sum(ratios) / len(ratios) if ratios else None, ratio_n=len(ratios),
                   lm_calls=sum(r.lm_calls for r in records), tokens_in=sum(r.tokens_in for r in records),
                   tokens_out=sum(r.tokens_out for r in records), cost_usd=cost,
                   tokens_per_solved=tokens / strict if strict else None,
                   cost_per_solved=cost / strict if strict else None,
                   lm_errors=sum(1 for r in records if r.error))


def entries(runs: list[Run]) -> list[Entry]:
    """Every result of every run, labelled; a method run with several max_rounds gets one label each."""
    rounds_seen: dict[str, set[int | None]] = defaultdict(set)
    for run in runs:
        for record in run.records:
            rounds_seen[record.method].add(run.max_rounds)
    out = []
    for run in runs:
        for record in run.records:
            label = record.method
            if len(rounds_seen[record.method]) > 1:
                label = f"{record.method} (max_rounds={run.max_rounds if run.max_rounds is not None else '?'})"
            out.append(Entry(run=run, record=record, method=label))
    return out


def group(items: Iterable[Entry], key: Callable[[Entry], object]) -> dict[object, list[Entry]]:
    """Entries by key, keys in first-seen order."""
    groups: dict[object, list[Entry]] = defaultdict(list)
    for item in items:
        groups[key(item)].append(item)
    return dict(groups)


def stats(items: Iterable[Entry]) -> Stats:
    return Stats.of(e.record for e in items)


def task_order(tasks: Iterable[str]) -> list[str]:
    """Tasks in the paper's row order, others after them alphabetically."""
    paper = list(TASK_TITLES)
    return sorted(set(tasks), key=lambda t: (paper.index(t) if t in paper else len(paper), t))


def method_order(methods: Iterable[str]) -> list[str]:
    """Method labels in the paper's column order (by base name), others after them alphabetically."""
    def key(label: str) -> tuple[int, str]:
        base = label.split(" (", 1)[0]
        return (METHODS.index(base) if base in METHODS else len(METHODS), label)

    return sorted(set(methods), key=key)


def model_label(model: str, is_oracle: bool) -> str:
    """How a model is named in reports; the oracle is always marked as not an LLM."""
    return f"{model} (oracle: reference solver, not an LLM)" if is_oracle else model
