"""A method's trace laid out for an instance page: each round's steps, each step by its type."""

from __future__ import annotations

import json
from html import escape
from typing import Any

from csp.faults import Fault
from csp.methods.result import (
    AnyStep,
    CheckRun,
    ComplexityCheck,
    ExecutionRecord,
    FaultStep,
    ProgramRun,
    SteerDecision,
    Transcript,
)
from csp.report.htmlbase import pre

FAULT_KINDS = {"model": "model fault (the instance is evaluated and failed)",
               "infrastructure": "infrastructure fault (not evaluated: not a result; a resumed run tries it again)"}


def fault_title(fault: Fault) -> str:
    """`model fault: truncated` or `infrastructure fault: timeout`."""
    return f"{fault.kind} fault: {fault.reason}"


def fault_rows(fault: Fault) -> list[tuple[str, str]]:
    """The fault as (label, value) pairs: kind, reason, message, and the role, model, address and status it names."""
    rows = [("kind", FAULT_KINDS.get(fault.kind, fault.kind)), ("reason", fault.reason), ("message", fault.message)]
    rows += [(label, str(value)) for label, value in (("role", fault.role), ("model", fault.model),
                                                      ("address", fault.api_base), ("HTTP status", fault.status))
             if value is not None]
    return rows


def fault_html(fault: Fault) -> str:
    """The fault as a small table, its underlying errors (when recorded) below it."""
    rows = "".join(f"<tr><td>{escape(label)}</td><td class=\"fault-{escape(label.replace(' ', '-'))}\">"
                   f"{escape(value)}</td></tr>" for label, value in fault_rows(fault))
    detail = f"<h5>underlying errors</h5>{pre(fault.detail, 'fault-detail')}" if fault.detail else ""
    return f"<table class=\"fault\">{rows}</table>{detail}"


def execution_html(execution: ExecutionRecord | None) -> str:
    """How a program's run ended, its time, stdout and (when any) stderr."""
    if execution is None:
        return "<p>No program was run.</p>"
    status = "timed out" if execution.timed_out else execution.killed_reason or f"exit code {execution.exit_code}"
    parts = [f"<p>Execution: {escape(str(status))}, {execution.wall_s:.2f} s</p>",
             "<h5>stdout</h5>", pre(execution.stdout or "(no output)", "stdout")]
    if execution.stderr.strip():
        parts += ["<h5>stderr</h5>", pre(execution.stderr, "stderr")]
    return "".join(parts)


def step_html(step: AnyStep) -> str:
    """One step: CSP's roles each in their own layout, any other method's step by `_generic_step`."""
    match step:
        case ProgramRun():
            parts = ["<h4>TaskLLM: program</h4>"]
            if step.guidance:
                parts += ["<h5>guidance received</h5>", pre(step.guidance)]
            if step.reasoning:
                parts += ["<h5>reasoning</h5>", pre(step.reasoning)]
            parts += ["<h5>program</h5>", pre(step.program or "(no code)", "program"), execution_html(step.execution),
                      f"<p>Answer taken from: {escape(str(step.answer_source or '?'))}</p>"]
            return "".join(parts)
        case CheckRun():
            parts = [f"<h4>CheckLLM: attempt {step.attempt + 1}</h4>"]
            if step.failure:
                parts.append(f"<p>Failed: {escape(step.failure)}</p>")
            parts += ["<h5>checking program</h5>", pre(step.program or "(no code)")]
            if step.execution is not None:
                parts += ["<h5>checker verdict (program output)</h5>", execution_html(step.execution)]
            return "".join(parts)
        case ComplexityCheck():
            report = step.report
            score, threshold, scorer = (report.score, report.threshold, report.scorer) if report else ("-", "-", "-")
            return (f"<h4>Symbolic complexity checker</h4><p>score {escape(str(score))} "
                    f"(threshold {escape(str(threshold))}; scorer {escape(str(scorer))})"
                    f"</p>{pre(report.summary if report else '(no summary)')}")
        case FaultStep():
            if step.fault is None:
                return "<h4>Fault</h4><p>The method was ended by a fault (not recorded).</p>"
            return f"<h4>Fault ({escape(step.fault.kind)}): {escape(step.fault.reason)}</h4>{fault_html(step.fault)}"
        case SteerDecision():
            return (f"<h4>SteerLLM: decision <span class=\"decision\">{escape(step.decision)}</span></h4>"
                    + (pre(step.guidance) if step.guidance else ""))
    return _generic_step(step)


def _generic_step(step: AnyStep) -> str:
    """Any other method's step: its program and execution laid out as CSP's are, the rest as JSON."""
    parts = [f"<h4>{escape(step.kind.replace('_', ' '))}</h4>"]
    rest: dict[str, Any] = dict(step.model_dump(mode="json")["data"])
    for key in ("reasoning", "thought"):
        if rest.get(key):
            parts += [f"<h5>{key}</h5>", pre(str(rest.pop(key)))]
    program = rest.pop("program", None)
    args = rest.get("args")
    if not program and isinstance(args, dict) and args.get("code"):
        program = rest.pop("args")["code"]  # a code-interpreter tool call
    if program:
        parts += ["<h5>program</h5>", pre(str(program), "program")]
    if isinstance(rest.get("execution"), dict):
        parts.append(execution_html(ExecutionRecord.model_validate(rest.pop("execution"))))
    if rest.get("observation"):
        parts += ["<h5>tool output</h5>", pre(str(rest.pop("observation")))]
    if rest:
        parts.append(pre(json.dumps(rest, indent=1, default=str)))
    return "".join(parts)


def rounds_html(trace: Transcript) -> str:
    """Every step of the trace, grouped by round."""
    if not len(trace):
        return "<p>No trace was recorded.</p>"
    by_round: dict[int, list[AnyStep]] = {}
    for step in trace:
        by_round.setdefault(step.round, []).append(step)
    return "".join(f"<section class=\"round\"><h3>Round {rnd + 1}</h3>{''.join(step_html(s) for s in steps)}</section>"
                   for rnd, steps in sorted(by_round.items()))
