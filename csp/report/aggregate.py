"""Success, optimality and cost statistics over groups of results, and the labels reports group by."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass
from typing import TypeVar

from pydantic import BaseModel, Field

from csp.faults import count_reasons, describe_counts
from csp.provenance import assignment
from csp.report.load import Run
from csp.report.published import METHODS, paper_tasks
from csp.run.labels import method_label
from csp.run.results import RESULTS_FILE, ResultRecord


@dataclass(frozen=True)
class Entry:
    """One result with the run it came from and the labels it is reported under."""

    run: Run
    record: ResultRecord
    method: str  # the method label: the method with every setting that changes its behaviour
    variant: str = ""  # the label without max_rounds: what a sweep of the round limit varies around

    @property
    def model(self) -> str:
        """The role assignment (one model, or each role's model): runs are grouped by all of it. Results on
        another split than `test` are other instances, so the split is part of the row (`gpt4o · split=dev`)."""
        roles = assignment(self.record.roles) if self.record.roles else self.record.model
        if self.record.recorded is not None:  # answered elsewhere: never pooled with the same model's runs here
            roles = f"{roles} · recorded by {self.record.recorded.source}"
        return roles if self.record.split == "test" else f"{roles} · split={self.record.split}"

    @property
    def is_oracle(self) -> bool:
        """Any role answered by the oracle makes the result an oracle result, never an LLM one."""
        return self.record.is_oracle or any(m.oracle for m in self.record.roles.values())

    @property
    def max_rounds(self) -> int | None:
        return self.run.max_rounds

    @property
    def finished(self) -> tuple[float, str]:
        """When the result was finished (older results: the results file's modification time), then the run."""
        when = self.record.finished_at.timestamp() if self.record.finished_at else _mtime(self.run)
        return when, str(self.run.path)


UNCLASSIFIED = "unclassified"  # an older result's error, written before faults had a class


def model_fault_reason(record: ResultRecord) -> str | None:
    """The reason of an evaluated record's model fault; an older result's error counts as `unclassified`."""
    if record.fault is not None:
        return record.fault.reason if not record.fault.is_infrastructure else None
    return UNCLASSIFIED if record.error else None


class Stats(BaseModel):
    """Aggregates over a set of results; success per solved counts use strict scoring.

    An infrastructure fault is not a result: such records are counted in `not_evaluated` (by reason) and in
    nothing else of the success statistics; `n` and every percentage are over the evaluated records. A model
    fault is a result, a failed one, counted in `model_faults` by reason (`truncated` apart as well).
    Spend (tokens, cost, calls) is over every record, evaluated or not: those calls were made.
    """

    n: int  # evaluated results: the denominator of every percentage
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
    model_faults: int = 0  # evaluated records failed by the model's own reply (older results: any error)
    model_fault_reasons: dict[str, int] = Field(default_factory=dict)
    truncated: int = 0  # model faults whose reply was cut at the output limit
    not_evaluated: int = 0  # records ended by an infrastructure fault: not results
    not_evaluated_reasons: dict[str, int] = Field(default_factory=dict)
    cached_calls: int = 0  # answered by DSPy's cache: free, not in lm_calls or cost_usd
    cached_cost_usd: float = 0.0  # what those calls cost when first made

    @classmethod
    def of(cls, records: Iterable[ResultRecord]) -> Stats:
        every = list(records)
        records = [r for r in every if r.evaluated]
        skipped = [r for r in every if not r.evaluated]
        n = len(records)
        strict = sum(r.success_strict for r in records)
        paper = sum(r.success_paper for r in records)
        ratios = [r.ratio for r in records if r.success_strict and r.ratio is not None]
        tokens = sum(r.tokens_in + r.tokens_out for r in every)
        cost = sum(r.cost_usd for r in every)
        faults = count_reasons(reason for r in records if (reason := model_fault_reason(r)) is not None)
        return cls(n=n, solved_strict=strict, solved_paper=paper, pct_strict=100 * strict / n if n else 0.0,
                   pct_paper=100 * paper / n if n else 0.0,
                   mean_ratio=sum(ratios) / len(ratios) if ratios else None, ratio_n=len(ratios),
                   lm_calls=sum(r.lm_calls for r in every), tokens_in=sum(r.tokens_in for r in every),
                   tokens_out=sum(r.tokens_out for r in every), cost_usd=cost,
                   cached_calls=sum(r.cached_calls for r in every),
                   cached_cost_usd=sum(r.cached_cost_usd for r in every),
                   tokens_per_solved=tokens / strict if strict else None,
                   cost_per_solved=cost / strict if strict else None,
                   model_faults=sum(faults.values()), model_fault_reasons=faults, truncated=faults.get("truncated", 0),
                   not_evaluated=len(skipped),
                   not_evaluated_reasons=count_reasons(r.fault.reason if r.fault else "?" for r in skipped))

    def faults_cell(self) -> str:
        """The model faults, by reason: `3 (truncated 2, unparseable 1)`, or `0`."""
        return f"{self.model_faults} ({describe_counts(self.model_fault_reasons)})" if self.model_faults else "0"

    def not_evaluated_cell(self) -> str:
        """The infrastructure faults, by reason: `4 (timeout 3, server_error 1)`, or `0`."""
        return f"{self.not_evaluated} ({describe_counts(self.not_evaluated_reasons)})" if self.not_evaluated else "0"


def _mtime(run: Run) -> float:
    try:
        return (run.path / RESULTS_FILE).stat().st_mtime
    except OSError:
        return 0.0


def _variant(run: Run, record: ResultRecord, label: str) -> str:
    method = run.config.get("method")
    if not isinstance(method, dict):
        return label
    tag = record.program.tag if record.program else None
    return method_label(method, program_tag=tag, ignore={"max_rounds"})


def with_prompt_variant(label: str, prompt_variant: str) -> str:
    """A method label with the prompt variant it ran under (`csp [mystery]`); plain labels stay as they are."""
    return label if prompt_variant == "plain" else f"{label} [{prompt_variant}]"


def without_prompt_variant(label: str) -> tuple[str, str]:
    """(the method label, the prompt variant) of a label `with_prompt_variant` made."""
    if label.endswith("]") and " [" in label:
        base, tag = label[:-1].rsplit(" [", 1)
        return base, tag
    return label, "plain"


def entries(runs: list[Run]) -> list[Entry]:
    """Every result of every run, labelled by its method label and prompt variant (never pooled across either)."""
    out = []
    for run in runs:
        sweep_bases: dict[tuple[str, str | None], str] = {}  # one derivation per run and program, not per line
        for record in run.records:
            label = record.method_label or record.method
            key = (label, record.program.sha256 if record.program else None)
            if key not in sweep_bases:
                sweep_bases[key] = _variant(run, record, label)
            out.append(Entry(run=run, record=record, method=with_prompt_variant(label, record.variant),
                             variant=with_prompt_variant(sweep_bases[key], record.variant)))
    return out


COUNT_ONCE_RULE = ("Each instance counts once per task, split, method label and role assignment: when several runs "
                   "evaluated it, the result finished last is counted (its finish time; for results written before "
                   "finish times were recorded, the modification time of its run's results file). An evaluated "
                   "result always wins over an infrastructure fault, which is not a result.")


def count_once(items: list[Entry]) -> tuple[list[Entry], list[Entry]]:
    """The entries counted (one per instance of each cell: the latest finished among its evaluated results,
    else its latest infrastructure fault) and those it supersedes."""
    latest: dict[tuple[str, str, str, str, str], Entry] = {}

    def rank(e: Entry) -> tuple[bool, tuple[float, str]]:
        return e.record.evaluated, e.finished

    for e in items:
        key = (e.record.task, e.record.split, e.method, e.model, e.record.instance_id)
        if key not in latest or rank(e) > rank(latest[key]):
            latest[key] = e
    kept = {id(e) for e in latest.values()}
    return [e for e in items if id(e) in kept], [e for e in items if id(e) not in kept]


K = TypeVar("K", bound=Hashable)


def group(items: Iterable[Entry], key: Callable[[Entry], K]) -> dict[K, list[Entry]]:
    """Entries by key, keys in first-seen order."""
    groups: dict[K, list[Entry]] = defaultdict(list)
    for item in items:
        groups[key(item)].append(item)
    return dict(groups)


def stats(items: Iterable[Entry]) -> Stats:
    return Stats.of(e.record for e in items)


def task_order(tasks: Iterable[str]) -> list[str]:
    """Tasks in the paper's row order, others after them alphabetically."""
    paper = list(paper_tasks())
    return sorted(set(tasks), key=lambda t: (paper.index(t) if t in paper else len(paper), t))


def base_name(label: str) -> str:
    """The paper's method a label is exactly, or the label itself (a variant has no published number)."""
    return label.split(" (", 1)[0]


def method_order(methods: Iterable[str]) -> list[str]:
    """Method labels in the paper's column order (exact paper methods first), variants after them alphabetically."""
    def key(label: str) -> tuple[int, str]:
        base = base_name(label)
        return (METHODS.index(base) if base in METHODS else len(METHODS), label)

    return sorted(set(methods), key=key)


def model_label(model: str, is_oracle: bool) -> str:
    """How a model is named in reports; the oracle is always marked as not an LLM."""
    return f"{model} (oracle: reference solver, not an LLM)" if is_oracle else model
