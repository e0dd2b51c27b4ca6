"""`report.html`: the report's tables and plots (embedded as data URIs) and links to every instance page."""

from __future__ import annotations

import base64
from html import escape
from pathlib import Path

from csp.report.aggregate import UNCLASSIFIED, Entry, group, model_label
from csp.report.document import Report
from csp.report.htmlbase import inline, page, table_html, verdict_badge
from csp.report.instance_page import page_path, write_instance_page


def _img(path: Path, title: str) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    return f"<figure><img class=\"plot\" alt=\"{escape(title)}\" src=\"data:image/png;base64,{data}\"></figure>"


def _fault_cell(e: Entry) -> str:
    """`model: truncated`, `not evaluated: timeout`, `unclassified` (an older result's error), or ''."""
    r = e.record
    if r.fault is not None:
        return f"model: {r.fault.reason}" if r.evaluated else f"not evaluated: {r.fault.reason}"
    return UNCLASSIFIED if r.error else ""


def _instances_section(items: list[Entry], superseded: list[Entry]) -> str:
    parts = ["<h2 id=\"instances\">Instances</h2>"]
    dropped = {id(e) for e in superseded}
    for (run_name, task, method, model, oracle), members in group(
            [*items, *superseded], lambda e: (e.run.name, e.record.task, e.method, e.model, e.is_oracle)).items():
        badge = " <span class=\"badge oracle\">oracle: not an LLM</span>" if oracle else ""
        parts.append(f"<h3>{escape(f'{task} · {method} · {model_label(model, oracle)}')}{badge} "
                     f"<span class=\"note\">run {escape(str(run_name))}</span></h3>")
        parts.append("<table><thead><tr><th>instance</th><th>tier</th><th>strict</th><th>paper</th><th>ratio</th>"
                     "<th>rounds</th><th>fault</th></tr></thead><tbody>")
        for e in sorted(members, key=lambda e: e.record.instance_id):
            r = e.record
            href = page_path(e).as_posix()
            ratio = f"{r.ratio:.3f}" if r.ratio is not None else "-"
            css = "" if r.evaluated else " class=\"not-evaluated\""
            parts.append(f"<tr{css}><td><a class=\"instance\" data-instance=\"{escape(f'{e.run.name}/{r.instance_id}')}\" "
                         f"href=\"{escape(href)}\">{escape(r.instance_id)}</a>"
                         f"{' (not counted: a later run covers it)' if id(e) in dropped else ''}</td><td>{r.tier}</td>"
                         f"<td>{verdict_badge(r.strict)}</td><td>{verdict_badge(r.paper)}</td><td>{ratio}</td>"
                         f"<td>{r.rounds}</td><td class=\"fault\">{escape(_fault_cell(e))}</td></tr>")
        parts.append("</tbody></table>")
    return "\n".join(parts)


def write_html(report: Report, out: Path, *, draw_plans: bool = True) -> Path:
    """Write report.html and the instance pages into `out`."""
    body = [f"<h1>{escape(report.title)}</h1>"]
    if report.with_published:
        body.append("<p>Rows marked <span class=\"badge published-badge\">published</span> are the paper's numbers, "
                    "for reference; they are not results of these runs.</p>")
    body.append("<p><a href=\"#instances\">Instances</a> · <a href=\"report.md\">report.md</a> · "
                "<a href=\"runs.csv\">runs.csv</a> · <a href=\"instances.csv\">instances.csv</a></p>")
    for section in report.sections:
        level = min(section.level, 6)
        body.append(f"<h{level}>{escape(section.title)}</h{level}>")
        body += [f"<p>{inline(text)}</p>" for text in section.text]
        body += [table_html(table) for table in section.tables]
        body += [_img(plot.path, plot.title) for plot in section.plots]
    body.append(_instances_section(report.entries, report.superseded))
    for entry in [*report.entries, *report.superseded]:
        write_instance_page(entry, out, draw_plans=draw_plans)
    target = out / "report.html"
    target.write_text(page(report.title, "\n".join(body)))
    return target
