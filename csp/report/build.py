"""The whole report from run folders: report.md, CSV files, plots and report.html with instance pages."""

from __future__ import annotations

from pathlib import Path

from csp.report.aggregate import count_once, entries
from csp.report.csvout import write_all
from csp.report.document import build_report
from csp.report.html import write_html
from csp.report.load import ReportError, load_runs
from csp.report.markdown import report_markdown


def write_report(paths: list[Path], out: Path, *, with_published: bool = False, draw_plans: bool = True) -> list[Path]:
    """Aggregate every run under `paths` into `out`; returns the main files written."""
    runs = load_runs([Path(p) for p in paths])
    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ReportError(f"cannot write to {out}: {exc.strerror}") from None
    every = entries(runs)
    items, superseded = count_once(every)
    report = build_report(runs, items, out / "plots", with_published=with_published, superseded=superseded)
    md = out / "report.md"
    md.write_text(report_markdown(report, out))
    csvs = write_all(out, every, with_published=with_published, superseded=superseded)
    html = write_html(report, out, draw_plans=draw_plans)
    plots = [plot.path for section in report.sections for plot in section.plots]
    return [md, html, *csvs, *plots]
