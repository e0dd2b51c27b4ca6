"""Shared HTML pieces: the page shell with inline CSS (no external resources), escaping, verdict badges."""

from __future__ import annotations

import re
from html import escape
from typing import Any

from csp.report.tables import Table

CSS = """
body{font-family:system-ui,sans-serif;margin:1.5rem auto;max-width:76rem;padding:0 1rem;color:#222}
table{border-collapse:collapse;margin:.5rem 0 1rem;font-size:.9rem}
th,td{border:1px solid #ccc;padding:.25rem .5rem;text-align:right}
th:first-child,td:first-child{text-align:left}
tr.published td{font-style:italic;background:#f4f0ff;color:#444}
.badge{display:inline-block;padding:0 .4rem;border-radius:.3rem;font-size:.8rem;font-style:normal}
.published-badge{background:#7051c9;color:#fff}
.oracle{background:#a85d00;color:#fff}
.valid{background:#1d7a31;color:#fff}
.invalid{background:#b3261e;color:#fff}
pre{background:#f6f6f6;padding:.5rem;overflow:auto;max-height:30rem;white-space:pre-wrap}
.note{color:#555;font-size:.85rem}
img.plot{max-width:100%;border:1px solid #ddd;margin:.5rem 0}
tr.truncated td,tr.not-evaluated td{background:#fff4e0}
table.fault td{text-align:left}
section.round{border-left:3px solid #ccd;padding-left:1rem;margin:1rem 0}
table.facts td,table.facts th{text-align:left;vertical-align:top}
td.added{color:#1d5e2b}
td.deleted{color:#8a1c16}
code{background:#f0f0f0;padding:0 .2rem;border-radius:.2rem;font-size:.9em}
"""

# Markdown's inline code (`csp[max_rounds=1]`), which the report's texts share with report.md.
_INLINE_CODE = re.compile(r"`([^`]+)`")


def inline(text: str) -> str:
    """Escaped text with markdown's inline code as <code>, so no literal backticks reach the page."""
    return _INLINE_CODE.sub(r"<code>\1</code>", escape(text))


def page(title: str, body: str) -> str:
    """A complete HTML document; everything it needs is inside it."""
    return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{escape(title)}</title>"
            f"<style>{CSS}</style></head><body>\n{body}\n</body></html>\n")


def verdict_badge(verdict: dict[str, Any] | Any) -> str:
    data = verdict if isinstance(verdict, dict) else verdict.model_dump()
    valid = bool(data.get("valid"))
    label = "valid" if valid else f"invalid: {data.get('code', '?')}"
    return f"<span class=\"badge {'valid' if valid else 'invalid'}\">{escape(label)}</span>"


def table_html(table: Table) -> str:
    head = "".join(f"<th>{inline(c)}</th>" for c in table.columns)
    rows = []
    for row in table.rows:
        cells = [inline(c) for c in row.cells]
        if row.published:
            cells[0] += " <span class=\"badge published-badge\">published</span>"
        css = " class=\"published\"" if row.published else ""
        rows.append(f"<tr{css}>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    note = f"<p class=\"note\">{inline(table.note)}</p>" if table.note else ""
    return (f"<h5>{inline(table.title)}</h5><table><thead><tr>{head}</tr></thead><tbody>"
            + "".join(rows) + f"</tbody></table>{note}")


def pre(text: str | None, css: str = "") -> str:
    cls = f" class=\"{css}\"" if css else ""
    return f"<pre{cls}>{escape(text or '')}</pre>"
