"""What an optimisation folder tells: `optimize.md` (also printed at the end) and `optimize.json`, with the
dev set before and after, how it ended, and every call priced per role and phase."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from csp.lm.usage import Usage
from csp.optimize.accounting import UsageTable
from csp.optimize.checkpoint import Progress
from csp.optimize.estimate import Estimate
from csp.optimize.halt import Stop
from csp.provenance import ProgramProvenance, assignment

ORACLE_NOTE = ("Oracle roles: **{roles}** (the reference solver; not an LLM result — scores are trivially high, the "
               "run checks the plumbing; the program's demos come from the reference solver and a run of real models "
               "refuses it unless method.allow_oracle_program=true).")


class Ending(BaseModel):
    """How this attempt ended, and what it kept."""

    status: str  # finished | stopped
    stop: Stop | None = None
    kept: str = ""  # what was written when stopped
    resume: str = ""  # how to continue

    def line(self) -> str:
        if self.stop is None:
            return ""
        return f"stopped: {self.stop.line()}; {self.kept}" + (f"; {self.resume}" if self.resume else "")


def usage_rows(table: UsageTable) -> str:
    """The per-role, per-phase table in markdown, with totals by role and overall."""
    head = ("| role | phase | calls | tokens in | tokens out | cost | cached calls (free) | cached tokens in / out |\n"
            "|---|---|---:|---:|---:|---:|---:|---:|\n")
    lines = []
    for role, _total in table.by("role").items():
        for cell in (c for c in table.cells if c.role == role):
            lines.append(_row(role, cell.phase, cell.usage))
    for role, total in table.by("role").items():
        lines.append(_row(f"**{role}**", "all", total))
    for phase, total in table.by("phase").items():
        lines.append(_row("all", f"**{phase}**", total))
    lines.append(_row("**all**", "**all**", table.total()))
    return head + "\n".join(lines) + "\n"


def _row(role: str, phase: str, u: Usage) -> str:
    return (f"| {role} | {phase} | {u.calls:,} | {u.tokens_in:,} | {u.tokens_out:,} | ${u.cost_usd:.6f} | "
            f"{u.cached_calls:,} | {u.cached_tokens_in:,} / {u.cached_tokens_out:,} |")


def markdown(provenance: ProgramProvenance, *, n_train: int, n_dev: int, before: float | None, after: float | None,
             seconds: float, program_path: Path | None, ending: Ending, progress: Progress, usage: UsageTable,
             estimate: Estimate | None) -> str:
    """optimize.md: the table, how it ended, the usage and the estimate beside what was spent."""
    oracles = provenance.oracle_roles
    note = "\n" + ORACLE_NOTE.format(roles=", ".join(oracles)) + "\n" if oracles else ""
    pct = (lambda v: "—" if v is None else f"{100 * v:.1f}%")  # noqa: E731
    status = f"\n**Stopped:** {ending.line().removeprefix('stopped: ')}\n" if ending.stop else ""
    total = usage.total()
    estimated = (f"\nEstimate before the first call: {estimate.line().removeprefix('estimate: ')}.\nSpent: {total.calls:,} calls "
                 f"(+{total.cached_calls:,} answered by DSPy's cache, free), ${total.cost_usd:.6f}"
                 f"{' (the oracle: $0)' if oracles and len(oracles) == 3 else ''}.\n" if estimate else "")
    attempts = (f"\nAttempts: {len(progress.attempts)} ("
                + ", ".join(f"{a.status}{' by ' + a.stop.reason if a.stop else ''}" for a in progress.attempts)
                + "); the usage is theirs together.\n" if len(progress.attempts) > 1 else "")
    where = (f"Compiled program: `{program_path}` (load it with `method.program={program_path}`)\n"
             if program_path else "No program was written.\n")
    return (f"# Prompt optimisation: {provenance.task} · {provenance.method} · {assignment(provenance.roles)}\n"
            f"{note}{status}\n"
            f"| optimizer | train | dev | dev success before | dev success after | seconds |\n"
            f"|---|---:|---:|---:|---:|---:|\n"
            f"| {provenance.optimizer} | {n_train} | {n_dev} | {pct(before)} | {pct(after)} | {seconds:.1f} |\n\n"
            f"Proposer: {provenance.proposer}\n\n"
            f"## Calls, tokens and dollars (per role and phase)\n\n{usage_rows(usage)}{estimated}{attempts}\n{where}")


def report_json(*, settings: Any, provenance: ProgramProvenance, train: list[str], dev: list[str],
                before: Any, after: Any, program_path: Path | None, seconds: float, ending: Ending,
                progress: Progress, usage: UsageTable, estimate: Estimate | None) -> dict[str, Any]:
    """optimize.json: everything optimize.md shows, machine-readable."""
    return {
        "task": provenance.task, "method": settings.run.method.name, "model": settings.run.model.id,
        "is_oracle": bool(provenance.oracle_roles), "oracle_roles": provenance.oracle_roles,
        "roles": provenance.model_dump(mode="json")["roles"], "proposer": provenance.proposer,
        "optimizer": settings.optimizer.model_dump(), "train": train, "dev": dev,
        "dev_before": before.success if before else None, "dev_after": after.success if after else None,
        "before": before.rows if before else [], "after": after.rows if after else [],
        "program": str(program_path) if program_path else None, "provenance": provenance.model_dump(mode="json"),
        "seconds": seconds, "status": ending.status, "stop": ending.stop.model_dump(mode="json") if ending.stop else None,
        "stopped": ending.line() or None,
        "usage": {"total": usage.total().model_dump(),
                  "by_role": {k: v.model_dump() for k, v in usage.by("role").items()},
                  "by_phase": {k: v.model_dump() for k, v in usage.by("phase").items()},
                  "cells": [c.model_dump() for c in usage.cells]},
        "attempts": [a.model_dump(mode="json") for a in progress.attempts],
        "estimate": estimate.model_dump() if estimate else None,
    }


def write(out_dir: Path, text: str, data: dict[str, Any]) -> None:
    (out_dir / "optimize.md").write_text(text)
    (out_dir / "optimize.json").write_text(json.dumps(data, indent=1))
