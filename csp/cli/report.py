"""`python -m csp.report PATH... [-o OUT] [--published]`: tables, CSV, plots and HTML from run folders."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from csp.report.build import write_report
from csp.report.load import ReportError


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m csp.report", description=__doc__)
    p.add_argument("paths", nargs="+", type=Path,
                   help="run folders (with results.jsonl) or folders containing them, e.g. a multirun folder")
    p.add_argument("-o", "--out", type=Path, default=None,
                   help="output folder (default: the single PATH given, else ./report)")
    p.add_argument("--published", action="store_true",
                   help="overlay the paper's published success rates as reference rows marked published")
    p.add_argument("--no-plans", action="store_true", help="do not draw motion-task plans on instance pages")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    # The report's warnings (unreadable result lines or transcripts) as one `warning:` line each on stderr.
    logging.basicConfig(format="warning: %(message)s", level=logging.WARNING, stream=sys.stderr)
    out = args.out or (args.paths[0] if len(args.paths) == 1 else Path("report"))
    try:
        written = write_report(args.paths, out, with_published=args.published, draw_plans=not args.no_plans)
    except ReportError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
