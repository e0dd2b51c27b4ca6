"""The report of recorded runs: success per model and prompt as csp judges it beside the harness's own figure,
runs made here (the oracle's, labelled as such) on the same instances beside them but never pooled, the
agreement tables with every disagreement, and success by plan length per model.
"""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the headless backend)

from csp.recorded.agreement import Agreement, agreements  # noqa: E402
from csp.report.load import find_run_folders  # noqa: E402
from csp.report.markdown import table_markdown  # noqa: E402
from csp.report.plots import slug  # noqa: E402
from csp.report.tables import Table, TableRow  # noqa: E402
from csp.run.results import RESULTS_FILE, ResultRecord, ResultsFile  # noqa: E402
from csp.tasks.store import load_instances  # noqa: E402

CITATION = ("Answers and VAL labels: PlanBench (Valmeekam, Marquez, Olmo, Sreedharan, Kambhampati, *PlanBench: An "
            "Extensible Benchmark for Evaluating Large Language Models on Planning and Reasoning about Change*, NeurIPS "
            "2023 Datasets and Benchmarks), its published `llm_planning_analysis` results. VAL: Howey, Long, Fox, "
            "*VAL: Automatic Plan Validation, Continuous Effects and Mixed Initiative Planning Using PDDL*, ICTAI 2004. "
            "References: Fast Downward (Helmert, JAIR 2006), A* with LM-cut (Helmert and Domshlak, ICAPS 2009).")


def _pct(k: int, n: int) -> str:
    return f"{100 * k / n:.1f}% ({k}/{n})" if n else "-"


def _records(folder: Path) -> list[ResultRecord]:
    return ResultsFile(folder / RESULTS_FILE).read()


def success_table(task: str, recorded: dict[Path, list[ResultRecord]]) -> Table:
    """Per model and prompt file: PlanBench's figure (VAL's labels) beside csp's verdict on each reading."""
    table = Table(title=f"{task}: success per model and prompt (recorded answers, judged here)",
                  columns=["model", "prompt file", "answers", "VAL (PlanBench's figure)", "csp: extracted plan",
                           "csp: raw response (csp's reading)"],
                  note="VAL: PlanBench's own label of its extracted plan. csp: the strict validator on PlanBench's "
                       "extracted plan, and on the whole response read by csp (csp.recorded.reading). Recorded "
                       "elsewhere: no tokens, no cost, not run here.")
    for records in recorded.values():
        first = records[0]
        assert first.recorded is not None
        n = len(records)
        val = sum(bool(r.recorded and r.recorded.external_label) for r in records)
        table.rows.append(TableRow(cells=[first.model, first.recorded.prompt, str(n), _pct(val, n),
                                          _pct(sum(r.success_paper for r in records), n),
                                          _pct(sum(r.success_strict for r in records), n)]))
    return table


def here_table(task: str, here: list[ResultRecord], ids: set[str]) -> Table | None:
    """Runs made here on the recorded instances, by method and model (oracle roles named as the oracle)."""
    groups: dict[tuple[str, str], list[ResultRecord]] = defaultdict(list)
    for r in here:
        if r.task == task and r.instance_id in ids and r.evaluated:
            model = "oracle (reference solver, not an LLM)" if r.is_oracle else r.model
            groups[(r.method_label or r.method, model)].append(r)
    if not groups:
        return None
    table = Table(title=f"{task}: runs made here on the same instances (not pooled with the recorded answers)",
                  columns=["method", "model", "instances", "strict success", "paper success"])
    for (method, model), rs in sorted(groups.items()):
        table.rows.append(TableRow(cells=[method, model, str(len(rs)), _pct(sum(r.success_strict for r in rs), len(rs)),
                                          _pct(sum(r.success_paper for r in rs), len(rs))]))
    return table


def agreement_table(tables: list[Agreement]) -> Table:
    """Per result file: answers, VAL accepts, csp accepts and agreement per reading, disagreement classes."""
    table = Table(title="Agreement of csp with VAL per result file",
                  columns=["result file", "answers", "VAL accepts", "csp accepts (extracted)", "agree (extracted)",
                           "csp accepts (raw)", "agree (raw)", "legality disagreements", "disagreement classes"])
    for t in tables:
        classes = "; ".join(f"{reading}: {cls} ×{k}" for reading in ("extracted", "raw")
                            for cls, k in sorted(t.classes(reading).items())) or "none"
        if not t.comparable:
            classes = f"not compared: {t.why_not}"
        table.rows.append(TableRow(cells=[t.file, str(t.answers), str(t.external_accepts),
                                          str(t.csp_accepts.get("extracted", 0)),
                                          f"{t.agree.get('extracted', 0)}/{t.judged.get('extracted', 0)}",
                                          str(t.csp_accepts.get("raw", 0)),
                                          f"{t.agree.get('raw', 0)}/{t.judged.get('raw', 0)}", str(t.legality),
                                          classes]))
    return table


def disagreement_lines(tables: list[Agreement]) -> list[str]:
    """Every disagreement, per file: instance, its source file, both verdicts, the cause."""
    lines = ["## Every disagreement", ""]
    for t in tables:
        if not t.disagreements:
            continue
        lines += [f"**{t.file}**", "", "| instance | source | reading | csp | VAL | cause |", "|---|---|---|---|---|---|"]
        for d in t.disagreements:
            verdict = "accepts" if d.csp == "ok" else f"{d.csp}: {d.csp_message}"
            lines.append(f"| {d.instance_id} | {d.source or '-'} | {d.reading} | {verdict.replace('|', '/')} | "
                         f"{'accepts' if d.external else 'rejects'} | {d.cause} |")
        lines.append("")
    return lines


def plan_length_plot(task: str, recorded: dict[Path, list[ResultRecord]], out: Path) -> Path:
    """Success (csp, raw response) by optimal plan length, one line per model (one colour for a model in every
    panel, one legend), one panel per prompt file; each point's instance count in the legend's note."""
    cost = {i.id: i.reference.cost for i in load_instances(task) if i.reference is not None}
    by_prompt: dict[str, dict[str, list[ResultRecord]]] = defaultdict(dict)
    for records in recorded.values():
        first = records[0]
        assert first.recorded is not None
        by_prompt[first.recorded.prompt][first.model] = records
    prompts = sorted(by_prompt)
    models = sorted({m for per in by_prompt.values() for m in per})
    colour = {m: plt.get_cmap("tab10")(k % 10) for k, m in enumerate(models)}
    cols = min(2, len(prompts))
    rows = -(-len(prompts) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.4 * cols, 3.6 * rows + 0.9), squeeze=False, dpi=100)
    for ax in list(axes.flat)[len(prompts):]:
        ax.set_visible(False)
    for ax, prompt in zip(axes.flat, prompts, strict=False):
        for model, records in sorted(by_prompt[prompt].items()):
            by_length: dict[int, list[bool]] = defaultdict(list)
            for r in records:
                if r.instance_id in cost:
                    by_length[int(cost[r.instance_id])].append(r.success_strict)
            xs = sorted(by_length)
            ax.plot(xs, [100 * sum(by_length[x]) / len(by_length[x]) for x in xs], marker="o", markersize=3,
                    color=colour[model], alpha=0.85)
        ax.set_title(prompt, fontsize=9)
        ax.set_xlabel("optimal plan length (csp's reference)", fontsize=8)
        ax.set_ylabel("success, % (csp, raw response)", fontsize=8)
        ax.set_ylim(-3, 103)
        ax.grid(alpha=0.3)
    handles = [plt.Line2D([], [], color=colour[m], marker="o", markersize=3, label=m) for m in models]
    fig.legend(handles=handles, loc="lower center", ncol=min(5, len(models)), fontsize=8, frameon=False)
    lengths = sorted({int(c) for c in cost.values()})
    counts = ", ".join(f"{n}: {sum(int(c) == n for c in cost.values())}" for n in lengths)
    fig.suptitle(f"{task}: success by optimal plan length (recorded answers; instances per length {counts})",
                 fontsize=9)
    fig.tight_layout(rect=(0, 0.9 / (3.6 * rows + 0.9), 1, 1))
    path = out / f"plan_length_{slug(task)}.png"
    fig.savefig(path)
    plt.close(fig)
    return path


def write_report(recorded_root: Path, here_paths: list[Path], out: Path) -> Path:
    """`out/report.md` with its plots; recorded runs from `recorded_root`, runs made here from `here_paths`."""
    out.mkdir(parents=True, exist_ok=True)
    folders = find_run_folders([recorded_root])
    by_task: dict[str, dict[Path, list[ResultRecord]]] = defaultdict(dict)
    for folder in folders:
        records = [r for r in _records(folder) if r.recorded is not None]
        if records:
            by_task[records[0].task][folder] = records
    here = [r for folder in (find_run_folders(here_paths) if here_paths else []) for r in _records(folder)
            if r.recorded is None]
    lines = ["# Recorded LLM answers judged by csp", "", CITATION, ""]
    for task, recorded in sorted(by_task.items()):
        lines += [f"## {task}", "", *table_markdown(success_table(task, recorded))]
        ids = {r.instance_id for records in recorded.values() for r in records}
        made_here = here_table(task, here, ids)
        if made_here is not None:
            lines += table_markdown(made_here)
        plot = plan_length_plot(task, recorded, out)
        lines += [f"![success by plan length]({plot.name})", ""]
    tables = agreements(folders)
    lines += ["## Agreement with VAL", "", *table_markdown(agreement_table(tables)), *disagreement_lines(tables)]
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path
