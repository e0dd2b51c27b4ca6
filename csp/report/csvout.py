"""Tidy CSV files: one row per run aggregate, one per instance result, and the published numbers."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

from csp.faults import describe_counts
from csp.provenance import oracle_roles
from csp.report import published as pub
from csp.report.aggregate import UNCLASSIFIED, Entry, group, stats

RUN_KEYS = ["run", "path", "task", "method", "method_name", "model", "roles", "oracle_roles", "is_oracle", "split",
            "max_rounds", "program"]
INSTANCE_KEYS = [*RUN_KEYS, "instance_id", "tier", "counted", "success_strict", "success_paper", "strict_code",
                 "paper_code", "ratio", "rounds", "stop_reason", "lm_calls", "tokens_in", "tokens_out", "cost_usd",
                 "cached_calls", "cached_cost_usd", "seconds", "evaluated", "fault_kind", "fault_reason", "error"]


def _run_fields(e: Entry) -> dict[str, Any]:
    """`method` is the method label, `model` the role assignment (both what the report groups by)."""
    r = e.record
    roles = "; ".join(f"{role}={m.id}:{m.name}" for role, m in r.roles.items())
    program = f"{r.program.path} ({r.program.sha256[:12]})" if r.program else ""
    return {"run": e.run.name, "path": str(e.run.path), "task": r.task, "method": e.method, "method_name": r.method,
            "model": e.model, "roles": roles, "oracle_roles": " ".join(oracle_roles(r.roles)), "is_oracle": e.is_oracle,
            "split": r.split, "max_rounds": e.run.max_rounds, "program": program}


def run_rows(items: list[Entry]) -> list[dict[str, Any]]:
    """Per run (and task, method, model inside it): the run's identity and its Stats."""
    groups = group(items, lambda e: (e.run.name, e.record.task, e.method, e.model, e.is_oracle, e.record.split))
    return [{**_run_fields(members[0]), **_stats_fields(members)} for members in groups.values()]


def _stats_fields(members: list[Entry]) -> dict[str, Any]:
    """A group's Stats as CSV fields; the counts by reason as `timeout 3; server_error 1`."""
    fields = stats(members).model_dump()
    for key, value in fields.items():
        if isinstance(value, dict):
            fields[key] = describe_counts(value).replace(", ", "; ")
    return fields


def instance_rows(items: list[Entry], superseded: list[Entry] | None = None) -> list[dict[str, Any]]:
    """One row per result; `counted` is false for a result a later run of the same cell replaced, `evaluated`
    false for an infrastructure fault (not a result: in no success rate)."""
    dropped = {id(e) for e in superseded or []}
    rows = []
    for e in items:
        r = e.record
        rows.append({**_run_fields(e), "instance_id": r.instance_id, "tier": r.tier, "counted": id(e) not in dropped,
                     "success_strict": r.success_strict, "success_paper": r.success_paper,
                     "strict_code": r.strict.code, "paper_code": r.paper.code, "ratio": r.ratio, "rounds": r.rounds,
                     "stop_reason": r.stop_reason, "lm_calls": r.lm_calls, "tokens_in": r.tokens_in,
                     "tokens_out": r.tokens_out, "cost_usd": r.cost_usd, "cached_calls": r.cached_calls,
                     "cached_cost_usd": r.cached_cost_usd, "seconds": round(r.seconds, 3),
                     "evaluated": r.evaluated, **_fault_fields(e), "error": r.error or ""})
    return sorted(rows, key=lambda row: (row["task"], row["method"], row["model"], row["run"], row["instance_id"]))


def _fault_fields(e: Entry) -> dict[str, str]:
    """The fault's class and reason; an older result's error had no class: no kind, reason `unclassified`."""
    r = e.record
    if r.fault is not None:
        return {"fault_kind": r.fault.kind, "fault_reason": r.fault.reason}
    if r.error:
        return {"fault_kind": "", "fault_reason": UNCLASSIFIED}
    return {"fault_kind": "", "fault_reason": ""}


def write_csv(path: Path, rows: list[dict[str, Any]], columns: list[str] | None = None) -> Path:
    columns = columns or (list(rows[0]) if rows else [])
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
    return path


def write_all(out: Path, items: list[Entry], *, with_published: bool,
              superseded: list[Entry] | None = None) -> list[Path]:
    """runs.csv and instances.csv (and published.csv when asked) in `out`."""
    written = [write_csv(out / "runs.csv", run_rows(items)),
               write_csv(out / "instances.csv", instance_rows(items, superseded), INSTANCE_KEYS)]
    if with_published:
        rows = [{**v.model_dump(), "task": v.task or "average", "source": pub.SOURCE} for v in pub.all_values()]
        written.append(write_csv(out / "published.csv", rows))
    return written
