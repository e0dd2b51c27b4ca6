"""The per-run summary: success by tier under both scorings, written as `summary.md` and printed.

Success rates are over evaluated instances only: an instance whose latest attempt met an
infrastructure fault has no result, and is counted apart as not evaluated, with its reason.
"""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path
from typing import TYPE_CHECKING

from csp.faults import count_reasons, describe_counts
from csp.provenance import LoadedProgram, RoleModel, oracle_roles
from csp.run.results import ResultRecord

if TYPE_CHECKING:
    from csp.run.evaluation import RunEnd


def labels_markdown(method_label: str, roles: dict[str, RoleModel], program: LoadedProgram | None) -> list[str]:
    """What made the run: the method label, each role's model (oracle roles marked) and the loaded program."""
    lines = [f"Method: `{method_label}`", "",
             "Roles: " + "; ".join(f"{role} = {m.tag}" + (f" ({m.name})" if not m.oracle and m.name != m.tag else "")
                                   for role, m in roles.items()) + ".", ""]
    oracles = oracle_roles(roles)
    if oracles:
        lines += [f"**Oracle run**: the {', '.join(oracles)} role(s) are answered by the task's reference solver; "
                  "not an LLM result.", ""]
    if program:
        lines += [f"Program: {program.describe()}.", ""]
    return lines


def summary_markdown(records: list[ResultRecord], *, title: str, oracle: bool, program: str | None = None,
                     method_label: str | None = None, roles: dict[str, RoleModel] | None = None,
                     loaded: LoadedProgram | None = None, end: RunEnd | None = None) -> str:
    """A markdown table of success by tier (strict and paper), with totals, faults, tokens and cost."""
    by_tier: dict[int, list[ResultRecord]] = defaultdict(list)
    for record in records:
        by_tier[record.tier].append(record)
    lines = [f"# {title}", ""]
    if roles is not None and method_label is not None:
        lines += labels_markdown(method_label, roles, loaded)
    else:
        if oracle:
            lines += ["Model: **oracle** (answers come from the task's reference solver; not an LLM result).", ""]
        if program:
            lines += [f"Program: compiled program loaded from `{program}`.", ""]
    lines += ["| tier | evaluated | strict success | paper success | mean ratio (strict successes) | model faults "
              "| not evaluated |", "|---:|---:|---:|---:|---:|---|---|"]

    def row(name: str, group: list[ResultRecord]) -> str:
        evaluated = [r for r in group if r.evaluated]
        strict = sum(r.success_strict for r in evaluated)
        paper = sum(r.success_paper for r in evaluated)
        ratios = [r.ratio for r in evaluated if r.success_strict and r.ratio is not None]
        mean_ratio = f"{sum(ratios) / len(ratios):.3f}" if ratios else "-"
        n = len(evaluated)
        rate = (lambda k: f"{k} ({100 * k / n:.1f}%)") if n else (lambda k: "-")
        return (f"| {name} | {n} | {rate(strict)} | {rate(paper)} | {mean_ratio} | "
                f"{_reasons([r for r in evaluated if r.fault])} | {_reasons([r for r in group if not r.evaluated])} |")

    for tier in sorted(by_tier):
        lines.append(row(str(tier), by_tier[tier]))
    if records:
        lines.append(row("**all**", records))
    model_faults = [r for r in records if r.evaluated and (r.fault or r.error)]
    lines += ["", f"LM calls: {sum(r.lm_calls for r in records)}; tokens in/out: "
              f"{sum(r.tokens_in for r in records)}/{sum(r.tokens_out for r in records)}; "
              f"cost: ${sum(r.cost_usd for r in records):.4f}; instances with model faults: {len(model_faults)}; "
              f"not evaluated (infrastructure faults): {sum(not r.evaluated for r in records)}."]
    truncated = sum(1 for r in records if r.fault and r.fault.reason == "truncated")
    if truncated:
        lines += ["", f"Truncated replies (cut at the output limit): {truncated} instances."]
    cached = sum(r.cached_calls for r in records)
    if cached:  # served by DSPy's cache: free, so counted apart from the calls and spend above
        lines += ["", f"Cached calls (answered by DSPy's cache, $0 spent): {cached}; tokens in/out: "
                  f"{sum(r.cached_tokens_in for r in records)}/{sum(r.cached_tokens_out for r in records)}; "
                  f"first cost ${sum(r.cached_cost_usd for r in records):.4f}, not spent again."]
    variants = sorted({r.variant for r in records})
    if variants != ["plain"] and variants:  # a renamed vocabulary is a different experiment; say so up front
        lines += ["", "Variant: " + ", ".join(f"`{v}`" for v in variants) + "."]
    versions = sorted({(r.benchmark_version, r.instances_hash) for r in records if r.benchmark_version is not None})
    if versions:  # which benchmark produced these numbers
        lines += ["", "Benchmark: " + ", ".join(f"version {v} (instances {h})" for v, h in versions) + "."]
    isolations = sorted({r.isolation for r in records if r.isolation})
    if isolations:  # how the programs were sandboxed, as every result line records it
        lines += ["", "Sandbox: " + ", ".join(f"`{i}`" for i in isolations) + "."]
    codes: dict[str, int] = defaultdict(int)
    for record in records:
        if record.evaluated and not record.success_strict:
            codes[record.strict.code] += 1
    if codes:
        lines += ["", "Failures by rule (strict): " + ", ".join(f"`{c}` {n}" for c, n in sorted(codes.items()))]
    unsolved = [r for r in records if r.unsolved is not None]
    if unsolved:  # the step-wise oracle's failures, each with whether the step limit makes it impossible
        proven = sum(r.unsolved.proven for r in unsolved if r.unsolved is not None)
        lines += ["", f"Unsolved by the step-wise oracle: {len(unsolved)} ({proven} proven impossible within the "
                  "step limit):"]
        lines += [f"- `{r.instance_id}`: {r.unsolved.line()}" for r in unsolved if r.unsolved is not None]
    if end is not None:
        lines += [line for text in end.lines() for line in ("", text)]
    return "\n".join(lines) + "\n"


def _reasons(records: list[ResultRecord]) -> str:
    """`3 (timeout 2, auth 1)`: how many records, by fault reason; `-` for none."""
    if not records:
        return "-"
    return f"{len(records)} ({describe_counts(count_reasons(r.fault.reason if r.fault else 'lm_error' for r in records))})"


def write_summary(out_dir: Path, records: list[ResultRecord], *, title: str, oracle: bool,
                  program: str | None = None, method_label: str | None = None,
                  roles: dict[str, RoleModel] | None = None, loaded: LoadedProgram | None = None,
                  end: RunEnd | None = None) -> str:
    text = summary_markdown(records, title=title, oracle=oracle, program=program, method_label=method_label,
                            roles=roles, loaded=loaded, end=end)
    (Path(out_dir) / "summary.md").write_text(text)
    return text
