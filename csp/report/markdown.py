"""The report as markdown (`report.md`), plots linked by relative path."""

from __future__ import annotations

import os
from pathlib import Path

from csp.report.document import Report
from csp.report.tables import Table


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def table_markdown(table: Table) -> list[str]:
    lines = [f"**{table.title}**", "", "| " + " | ".join(map(_cell, table.columns)) + " |",
             "|" + "|".join(["---"] + ["---:"] * (len(table.columns) - 1)) + "|"]
    for row in table.rows:
        cells = [_cell(c) for c in row.cells]
        if row.published:
            cells = [f"*{c}*" if c != "-" else c for c in cells]
        lines.append("| " + " | ".join(cells) + " |")
    if table.note:
        lines += ["", table.note]
    return [*lines, ""]


def report_markdown(report: Report, out: Path) -> str:
    lines = [f"# {report.title}", ""]
    if report.with_published:
        lines += ["Rows in *italics* labelled published are the paper's numbers (reference only).", ""]
    for section in report.sections:
        lines += ["#" * section.level + " " + section.title, ""]
        for paragraph in section.text:
            lines += [f"- {paragraph}" if section.title == "Runs" else paragraph, ""]
        for table in section.tables:
            lines += table_markdown(table)
        for plot in section.plots:
            lines += [f"![{plot.title}]({os.path.relpath(plot.path, out)})", ""]
    return "\n".join(lines).rstrip() + "\n"
