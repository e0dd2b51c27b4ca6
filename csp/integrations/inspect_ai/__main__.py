"""`python -m csp.integrations.inspect_ai log FOLDER... [--log-dir logs]`: csp run folders as inspect logs for `inspect view`."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.integrations.inspect_ai", description=__doc__.splitlines()[0])
    subs = parser.add_subparsers(dest="command", required=True)
    log = subs.add_parser("log", help="write each run folder's results as an inspect log")
    log.add_argument("folders", nargs="+", metavar="FOLDER", help="run folders of `python -m csp`")
    log.add_argument("--log-dir", default="logs", help="where to write (default logs/, where inspect view looks)")
    args = parser.parse_args(argv)
    from csp.integrations.inspect_ai.run_log import write_run_log

    for folder in map(Path, args.folders):
        try:
            path = write_run_log(folder, Path(args.log_dir))
        except (OSError, ValueError) as exc:
            print(f"error: {folder}: {str(exc).splitlines()[0]}", file=sys.stderr)
            return 2
        print(f"{folder} -> {path}")
    print(f"view them with: inspect view --log-dir {args.log_dir}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
