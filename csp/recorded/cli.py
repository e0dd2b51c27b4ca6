"""The command line of recorded runs: `agreement DIR` prints one line per run folder, `report DIR` writes report.md."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from csp.errors import EXIT_USAGE


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m csp.recorded", description=__doc__.splitlines()[0])
    subs = parser.add_subparsers(dest="command", required=True)
    agree = subs.add_parser("agreement", help="one line per recorded run: csp's verdicts against the external labels")
    agree.add_argument("root", type=Path, help="a folder of recorded runs (e.g. outputs/recorded/planbench)")
    report = subs.add_parser("report", help="report.md: success per model and prompt, agreement, plan-length plots")
    report.add_argument("root", type=Path, help="a folder of recorded runs (e.g. outputs/recorded/planbench)")
    report.add_argument("--here", type=Path, nargs="*", default=[],
                        help="run folders made here (e.g. the oracle's) shown beside, on the same instances")
    report.add_argument("-o", "--out", type=Path, default=Path("outputs/recorded/report"), help="output folder")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run one command: 0 done, 2 bad input (one line)."""
    from csp.recorded.agreement import agreement_lines, recorded_folders
    from csp.report.load import ReportError

    args = _parser().parse_args(argv)
    if not args.root.is_dir():
        print(f"error: no such folder of recorded runs: {args.root}", file=sys.stderr)
        return EXIT_USAGE
    try:
        if args.command == "agreement":
            for line in agreement_lines(recorded_folders(args.root)):
                print(line)
        else:
            from csp.recorded.report import write_report

            print(write_report(args.root, args.here, args.out))
    except ReportError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    return 0
