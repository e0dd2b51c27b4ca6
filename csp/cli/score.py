"""`python -m csp score +task=NAME answers=FILE.jsonl [out=DIR] [split=test]`: judge answers recorded elsewhere.

Each line of the answers file (csp.recorded.answers) is judged as a run made here would judge it,
into one run folder per model (`out/<model>/`, default `outputs/score/<task>/<file name>/`), marked as
recorded: not run here, no tokens, no cost. Scoring the same file again keeps what is already judged.
Exit codes: 0 every line judged; 2 bad input (one line), or some lines could not be read (each named
on stderr with its number; every other line is judged).
"""

from __future__ import annotations

import sys
from pathlib import Path

from csp.errors import EXIT_USAGE, UsageError

KEYS = {"task", "answers", "out", "split"}


def parse_arguments(argv: list[str]) -> dict[str, str]:
    """`key=value` words (`+task=` as in a run's command line); one-line errors."""
    values: dict[str, str] = {}
    for word in argv:
        key, sep, value = word.removeprefix("+").partition("=")
        if not sep or key not in KEYS:
            raise UsageError(f"unexpected argument {word!r}: give {', '.join(sorted(KEYS))} as key=value "
                             "(e.g. +task=planbench_blocksworld answers=answers.jsonl)")
        values[key] = value
    for key in ("task", "answers"):
        if not values.get(key):
            raise UsageError(f"missing {key}=...: python -m csp score +task=NAME answers=FILE.jsonl")
    return values


def main(argv: list[str] | None = None) -> int:
    """Score one answers file; the exit code as the module docstring says."""
    from csp.recorded.answers import score_file
    from csp.recorded.runs import method_label
    from csp.run.results import RESULTS_FILE, ResultsFile
    from csp.run.summary import write_summary
    from csp.tasks.base import UnknownTask, get_task
    from csp.tasks.store import SpecError, load_instances

    argv = list(sys.argv[1:] if argv is None else argv)
    if any(a in {"-h", "--help"} for a in argv):
        print(__doc__)
        return 0
    try:
        values = parse_arguments(argv)
        answers = Path(values["answers"])
        if not answers.is_file():
            raise UsageError(f"answers file not found: {answers}")
        task = get_task(values["task"])
        instances = load_instances(task.name, values.get("split", "test"))
        out = Path(values.get("out") or Path("outputs") / "score" / task.name / answers.stem)
        report = score_file(task, instances, answers, out, warn=lambda m: print(f"warning: {m}", file=sys.stderr))
    except (UsageError, UnknownTask, SpecError) as exc:
        print(f"error: {str(exc).splitlines()[0]}", file=sys.stderr)
        return EXIT_USAGE
    for folder in report.folders:
        records = ResultsFile(folder / RESULTS_FILE).read()
        label = method_label("answers", answers.stem)
        text = write_summary(folder, records, title=f"{task.name} · {label} · {folder.name} (recorded elsewhere)",
                             oracle=False, method_label=label, roles=records[0].roles if records else {})
        print(text)
    print(f"{answers}: {report.lines} lines, {report.judged} judged, {report.kept} already judged, "
          f"{len(report.bad)} unreadable -> {', '.join(map(str, report.folders)) or 'no run folder'}", file=sys.stderr)
    return EXIT_USAGE if report.bad else 0
