"""The per-run summary: success by tier under both scorings, written as `summary.md` and printed."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

from csp.provenance import LoadedProgram, RoleModel, oracle_roles
from csp.run.results import ResultRecord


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
                     loaded: LoadedProgram | None = None) -> str:
    """A markdown table of success by tier (strict and paper), with totals, tokens and cost."""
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
    lines += ["| tier | instances | strict success | paper success | mean ratio (strict successes) |",
              "|---:|---:|---:|---:|---:|"]

    def row(name: str, group: list[ResultRecord]) -> str:
        strict = sum(r.success_strict for r in group)
        paper = sum(r.success_paper for r in group)
        ratios = [r.ratio for r in group if r.success_strict and r.ratio is not None]
        mean_ratio = f"{sum(ratios) / len(ratios):.3f}" if ratios else "-"
        return (f"| {name} | {len(group)} | {strict} ({100 * strict / len(group):.1f}%) | "
                f"{paper} ({100 * paper / len(group):.1f}%) | {mean_ratio} |")

    for tier in sorted(by_tier):
        lines.append(row(str(tier), by_tier[tier]))
    if records:
        lines.append(row("**all**", records))
    errors = [r for r in records if r.error]
    lines += ["", f"LM calls: {sum(r.lm_calls for r in records)}; tokens in/out: "
              f"{sum(r.tokens_in for r in records)}/{sum(r.tokens_out for r in records)}; "
              f"cost: ${sum(r.cost_usd for r in records):.4f}; instances with LM faults: {len(errors)}."]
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
        if not record.success_strict:
            codes[record.strict.code] += 1
    if codes:
        lines += ["", "Failures by rule (strict): " + ", ".join(f"`{c}` {n}" for c, n in sorted(codes.items()))]
    return "\n".join(lines) + "\n"


def write_summary(out_dir: Path, records: list[ResultRecord], *, title: str, oracle: bool,
                  program: str | None = None, method_label: str | None = None,
                  roles: dict[str, RoleModel] | None = None, loaded: LoadedProgram | None = None) -> str:
    text = summary_markdown(records, title=title, oracle=oracle, program=program, method_label=method_label,
                            roles=roles, loaded=loaded)
    (Path(out_dir) / "summary.md").write_text(text)
    return text
