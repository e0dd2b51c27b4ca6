"""`python -m csp.tasks`: list, show, solve, validate, generate, verify, render and export instances; import families; create one.

Every command works for any registered task through the Task contract and the instance store.
Commands live in `COMMANDS`; add one with the `@command(name, help, *arguments)` decorator.
Errors a user can cause (unknown task, missing or unreadable file, malformed spec YAML) print one
line on stderr and exit 2.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import time
from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NoReturn

from csp.errors import UsageError
from csp.tasks import store
from csp.tasks.base import Instance, Scoring, Task, UnknownTask, all_task_names, get_task, offered, task_names
from csp.tasks.store import SpecError
from csp.tasks.verify import VERIFY_HEADERS, VerifyReport, verify_task

EXIT_OK, EXIT_FAIL, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3
LIST_LIMIT = 30  # instance ids listed by `generate --check` before summarising the rest


# -- the command table ------------------------------------------------------------------------
@dataclass(frozen=True)
class Arg:
    """One argparse argument: the flags and keyword options of `add_argument`."""

    flags: tuple[str, ...]
    options: dict[str, Any] = field(default_factory=dict)


def arg(*flags: str, **options: Any) -> Arg:
    return Arg(flags, options)


@dataclass(frozen=True)
class Command:
    """A sub-command: its name, help line, arguments and the function that runs it."""

    name: str
    help: str
    arguments: tuple[Arg, ...]
    run: Callable[[argparse.Namespace], int]


COMMANDS: dict[str, Command] = {}


def command(name: str, help: str, *arguments: Arg) -> Callable[[Callable[[argparse.Namespace], int]], Callable]:
    """Decorator: register `fn(args) -> exit code` as the sub-command `name`."""

    def wrap(fn: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
        COMMANDS[name] = Command(name, help, tuple(arguments), fn)
        return fn

    return wrap


TASK = arg("task", help="task name (see `list`)")
INSTANCE = arg("instance", help="instance id (e.g. t1_00) or path to an instance YAML")


class _Parser(argparse.ArgumentParser):
    """argparse with usage errors on one line, like every other error of this command."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"error: {message} (see `{self.prog} --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python -m csp.tasks", description=__doc__.splitlines()[0])
    subs = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for cmd in COMMANDS.values():
        sub = subs.add_parser(cmd.name, help=cmd.help, description=cmd.help)
        for a in cmd.arguments:
            sub.add_argument(*a.flags, **a.options)
        sub.set_defaults(run=cmd.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run one command; returns the exit code (0 ok, 1 check failed, 2 bad input, 3 internal error)."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse already printed its one-line usage error
        return int(exc.code or 0)
    try:
        return args.run(args)
    except (SpecError, UnknownTask, UsageError) as exc:
        return _error(str(exc), EXIT_BAD_INPUT)
    except KeyboardInterrupt:
        return _error("interrupted", 130)
    except ImportError as exc:  # a task module that does not import (tasks are discovered by importing all)
        if os.environ.get("CSP_DEBUG"):
            raise
        return _error(f"a task module failed to import: {_first_line(exc)}", EXIT_INTERNAL)
    except Exception as exc:
        if os.environ.get("CSP_DEBUG"):
            raise
        return _error(f"internal error ({type(exc).__name__}): {_first_line(exc)}; set CSP_DEBUG=1 for the traceback",
                      EXIT_INTERNAL)


def _error(message: str, code: int) -> int:
    print(f"error: {_first_line(message)}", file=sys.stderr)
    return code


def _first_line(value: object) -> str:
    text = str(value).strip()
    return text.splitlines()[0] if text else type(value).__name__


# -- shared helpers ---------------------------------------------------------------------------
def load(task_name: str, ref: str) -> tuple[Task, Instance]:
    """The task and one of its instances (by id or YAML path), with one-line errors."""
    task = get_task(task_name)
    try:
        return task, store.find_instance(task_name, ref)
    except OSError as exc:  # a directory, a permission problem: still one line
        raise UsageError(f"cannot read instance {ref}: {exc.strerror or exc}") from exc


def read_text(path: str) -> str:
    """A text file's content (`-` is stdin), with one-line errors."""
    if path == "-":
        return sys.stdin.read()
    try:
        return Path(path).read_text()
    except FileNotFoundError as exc:
        raise UsageError(f"answer file not found: {path}") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"cannot read answer file {path}: {_first_line(exc)}") from exc


def format_table(headers: list[str], rows: Iterable[list[Any]]) -> str:
    """A plain aligned text table (plain text so it pipes and diffs well)."""
    cells = [[str(h) for h in headers]] + [[_fmt(v) for v in row] for row in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(headers))]
    lines = ["  ".join(v.ljust(w) for v, w in zip(r, widths, strict=True)).rstrip() for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.3f}"
    return str(value)


def progress(items: list, desc: str) -> Iterable:
    """Iterate with a progress bar on stderr (only when stderr is a terminal)."""
    from tqdm import tqdm

    return tqdm(items, desc=desc, file=sys.stderr, leave=False, disable=None)


def resolve_tasks(name: str) -> list[str]:
    if name == "all":
        return task_names()
    get_task(name)  # raises UnknownTask with the list of known names
    return [name]


# -- list -------------------------------------------------------------------------------------
@command("list", "tasks, their frozen instance counts per tier and what each family offers beyond the core")
def cmd_list(args: argparse.Namespace) -> int:
    rows = []
    for name in all_task_names():
        offers = " ".join(offered(get_task(name)))
        try:
            tiers = _tier_counts(name)
        except SpecError as exc:
            rows.append([name, 0, f"({_first_line(exc)})", offers])
            continue
        rows.append([name, sum(tiers.values()), " ".join(f"t{t}:{n}" for t, n in sorted(tiers.items())), offers])
    print(format_table(["task", "instances", "per tier", "offers"], rows))
    return EXIT_OK


_ID = re.compile(r"^t(\d+)_\d+$")


def _tier_counts(task_name: str) -> Counter[int]:
    """Instances per tier, read from the file names the store writes (`t{tier}_{index}`) when they all
    follow that pattern, so listing stays instant; otherwise from the files themselves."""
    directory = store.instances_dir(task_name)
    matches = [_ID.match(p.stem) for p in directory.glob("*.yaml")] if directory.is_dir() else []
    if matches and all(matches):
        return Counter(int(m.group(1)) for m in matches if m)
    return Counter(inst.tier for inst in store.load_instances(task_name))


# -- show -------------------------------------------------------------------------------------
@command(
    "show",
    "print an instance (YAML, or JSON with --json), with --prompt also its prompt text",
    TASK,
    INSTANCE,
    arg("--json", action="store_true", help="print JSON instead of YAML"),
    arg("--prompt", action="store_true", help="also print the prompt text given to every method"),
)
def cmd_show(args: argparse.Namespace) -> int:
    task, instance = load(args.task, args.instance)
    if args.json:
        data = instance.model_dump(mode="json")
        if args.prompt:
            data["prompt"] = task.prompt(instance)
        print(json.dumps(data, indent=2))
    else:
        print(store.instance_to_yaml(instance), end="")
        if args.prompt:
            print("--- prompt ---")
            print(task.prompt(instance))
    return EXIT_OK


# -- solve ------------------------------------------------------------------------------------
@command(
    "solve",
    "print the stored reference answer (stdout, ready for `validate`) and its cost (stderr)",
    TASK,
    INSTANCE,
    arg("--fresh", action="store_true", help="solve again instead of using the stored reference"),
    arg("--budget", type=float, default=None, metavar="S", help="solver time budget in seconds (with --fresh)"),
)
def cmd_solve(args: argparse.Namespace) -> int:
    task, instance = load(args.task, args.instance)
    ref = instance.reference
    origin = "stored"
    if args.fresh or ref is None:
        ref = task.solve(instance, budget_s=args.budget)
        origin = "fresh" if args.fresh else "fresh (no stored reference)"
    print(ref.answer)
    status = "proven optimal" if ref.proven else f"lower bound {ref.lower_bound:g} ({ref.bound_method})"
    print(f"cost {ref.cost:g}, {status}; {origin}, solver {ref.solver}, {ref.seconds:.3f} s", file=sys.stderr)
    return EXIT_OK


# -- validate ---------------------------------------------------------------------------------
@command(
    "validate",
    "judge an answer file; prints one JSON verdict line; exit 0 valid, 1 invalid, 2 bad input",
    TASK,
    INSTANCE,
    arg("answer_file", metavar="ANSWER_FILE", help="text file with the answer (`-` for stdin)"),
    arg("--scoring", choices=[s.value for s in Scoring], default=Scoring.STRICT.value, help="default: strict"),
)
def cmd_validate(args: argparse.Namespace) -> int:
    task, instance = load(args.task, args.instance)
    text = read_text(args.answer_file)
    verdict = task.check(instance, text, Scoring(args.scoring))
    print(verdict.model_dump_json())
    return EXIT_OK if verdict.valid else EXIT_FAIL


# -- generate ---------------------------------------------------------------------------------
@command(
    "generate",
    "rewrite the frozen instances from the spec (keeping references of unchanged instances); "
    "--check only reports what would change",
    TASK,
    arg("--check", action="store_true", help="exit 1, listing the instances, if regenerating would change any"),
    arg("--budget", type=float, default=None, metavar="S", help="solver budget per new instance (seconds)"),
)
def cmd_generate(args: argparse.Namespace) -> int:
    from csp.tasks.freeze import freeze, problem_fields, read_frozen

    task = get_task(args.task)
    spec = store.load_spec(args.task)
    if spec.task != args.task:
        raise UsageError(f"spec {store.spec_path(args.task)} is for task {spec.task!r}, not {args.task!r}")
    fresh = list(store.generate_instances(task, spec))
    directory = store.instances_dir(args.task)
    if args.check:
        frozen = read_frozen(task, directory)
        changed = [i.id for i in fresh if i.id not in frozen or problem_fields(frozen[i.id]) != problem_fields(i)]
        stale = sorted(set(frozen) - {i.id for i in fresh})
        if not changed and not stale:
            print(f"{args.task}: all {len(fresh)} frozen instances match the spec")
            return EXIT_OK
        print(f"{args.task}: regenerating would change {len(changed)} and remove {len(stale)} instance files")
        listed = [f"{'changed' if i in frozen else 'new'}: {i}" for i in changed] + [f"stale: {i}" for i in stale]
        for line in listed[:LIST_LIMIT]:
            print(f"  {line}")
        if len(listed) > LIST_LIMIT:
            print(f"  ... and {len(listed) - LIST_LIMIT} more")
        return EXIT_FAIL
    report = freeze(task, fresh, directory, budget_s=args.budget, progress=progress)
    print(f"{args.task}: wrote {len(report.written)} instances to {directory} ({report.solved} solved now, "
          f"{report.kept} references kept, {report.stale_removed} stale files removed; {report.proven} proven optimal)")
    for line in report.errors:
        print(f"  not written: {line}")
    return EXIT_FAIL if report.errors else EXIT_OK


# -- verify -----------------------------------------------------------------------------------
def print_verify(reports: list[VerifyReport]) -> None:
    """The verify table, then one line per problem found."""
    print(format_table(VERIFY_HEADERS, [r.row() for r in reports]))
    for r in reports:
        if r.error:
            print(f"{r.task}: {r.error}")
        for problem in r.problems:
            print(f"{r.task}: {problem}")


@command(
    "verify",
    "check every stored reference plan and cost, re-solve each instance within the budget, print a table; "
    "exit 1 on any invalid plan or cost mismatch",
    arg("task", help="task name, or `all`"),
    arg("--budget", type=float, default=2.0, metavar="SECONDS", help="re-solve budget per instance (default 2)"),
    arg("--full", action="store_true", help="re-prove everything, however long it takes"),
)
def cmd_verify(args: argparse.Namespace) -> int:
    names = resolve_tasks(args.task)
    reports = [verify_task(name, None if args.full else args.budget, progress) for name in names]
    print_verify(reports)
    return EXIT_OK if all(r.ok for r in reports) else EXIT_FAIL


# -- render -----------------------------------------------------------------------------------
@command(
    "render",
    "draw an instance, and a plan if given (first violation marked), to PNG or GIF",
    TASK,
    INSTANCE,
    arg("answer_file", metavar="ANSWER_FILE", nargs="?", default=None, help="answer text file (optional)"),
    arg("-o", "--out", required=True, metavar="OUT", help="output image path"),
    arg("--gif", action="store_true", help="animate the plan over time"),
    arg("--frames", type=int, default=60, metavar="N", help="frames of the animation (default 60)"),
)
def cmd_render(args: argparse.Namespace) -> int:
    import csp.report.render

    task, instance = load(args.task, args.instance)
    try:
        csp.report.render.drawer(task.name)
    except ValueError as exc:
        raise UsageError(str(exc)) from exc
    answer = read_text(args.answer_file) if args.answer_file else None
    try:
        out = csp.report.render.render(task.name, instance, answer, Path(args.out), gif=args.gif,
                                       frames=max(args.frames, 1))
    except csp.report.render.UnreadableAnswer as exc:
        raise UsageError(f"{args.answer_file}: {exc}; leave the answer file out to draw the instance alone") from None
    except csp.report.render.RenderError as exc:
        raise UsageError(str(exc)) from None
    print(out)
    return EXIT_OK


# -- import-published -------------------------------------------------------------------------
@command(
    "import-published",
    "read the paper's released data (its dataset_gather folder) into the `published` split of each task, "
    "with references solved within the budget; prints the instances each task got",
    arg("dir", metavar="DIR", help="the published dataset_gather folder"),
    arg("--out-root", default=None, metavar="PATH", help="tasks folder to write <task>/published/ into "
        "(default: the project's tasks/)"),
    arg("--tasks", nargs="+", default=None, metavar="TASK", help="only these tasks (default: every one found)"),
    arg("--budget", type=float, default=None, metavar="S", help="solver budget per new instance in seconds "
        "(default 0.2; unproven references keep their lower bound)"),
    arg("--refresh-unproven", action="store_true", help="re-solve stored references that are not proven "
        "(e.g. with a larger --budget), keeping the better one"),
    arg("--verbose", action="store_true", help="list every duplicate and quirk note"),
)
def cmd_import_published(args: argparse.Namespace) -> int:
    from csp.published.importer import DEFAULT_BUDGET_S, import_published

    budget = DEFAULT_BUDGET_S if args.budget is None else args.budget
    if budget <= 0:
        raise UsageError("--budget must be positive")
    began = time.perf_counter()
    try:
        reports = import_published(Path(args.dir), Path(args.out_root) if args.out_root else None,
                                   args.tasks, budget, progress, args.refresh_unproven)
    except ValueError as exc:
        raise UsageError(str(exc)) from exc
    for r in reports:
        print(r.summary())
        for line in r.notes if args.verbose else []:
            print(f"  note: {line}")
        for line in r.duplicates if args.verbose else r.duplicates[:3]:
            print(f"  duplicate dropped: {line}")
        if not args.verbose and len(r.duplicates) > 3:
            print(f"  ... and {len(r.duplicates) - 3} more duplicates (--verbose lists them)")
        for line in r.errors:
            print(f"  unreadable: {line}")
    total = sum(r.written for r in reports)
    print(f"imported {total} instances into {len(reports)} tasks in {time.perf_counter() - began:.1f} s")
    return EXIT_FAIL if any(r.errors for r in reports) else EXIT_OK


# -- import-pddl ------------------------------------------------------------------------------
@command(
    "import-pddl",
    "build a task family from a PDDL domain and problem files (or folders): references by Fast Downward, "
    "tiers by object count; prints a one-line summary",
    arg("domain", metavar="DOMAIN", help="the domain file"),
    arg("problems", nargs="+", metavar="PROBLEM", help="problem files, or folders of *.pddl files"),
    arg("--name", required=True, help="the task name to create (an identifier)"),
    arg("--budget", type=float, default=2.0, metavar="S", help="A* with LM-cut budget per problem (default 2)"),
    arg("--skip-bad", action="store_true", help="reject malformed or unsupported problems instead of stopping"),
)
def cmd_import_pddl(args: argparse.Namespace) -> int:
    from csp.tasks.pddl.importer import import_pddl
    from csp.tasks.pddl.reader import PddlError

    existing = get_task(args.name) if args.name in all_task_names() else None
    if existing is not None and not hasattr(existing, "domain_text"):
        raise UsageError(f"{args.name!r} is a built-in task; choose another --name")
    if not Path(args.domain).is_file():
        raise UsageError(f"domain file not found: {args.domain}")
    if not args.budget > 0:
        raise UsageError(f"--budget must be a positive number of seconds, got {args.budget:g}")
    try:
        report = import_pddl(Path(args.domain), args.problems, args.name, args.budget, skip_bad=args.skip_bad,
                             progress=progress)
    except PddlError as exc:
        raise UsageError(str(exc)) from exc
    print(report.summary())
    return EXIT_OK if report.imported else EXIT_FAIL


# -- export -----------------------------------------------------------------------------------
@command(
    "export",
    "write a task's instances (prompt, id, tier, problem) for other harnesses, and their references as a "
    "separate file; prints both paths",
    TASK,
    arg("--format", dest="fmt", choices=["jsonl", "parquet"], default="jsonl", help="file format (default jsonl)"),
    arg("--split", default="test", help="which split (default test)"),
    arg("--out", default="exports", metavar="DIR", help="folder to write into (default exports/)"),
)
def cmd_export(args: argparse.Namespace) -> int:
    from csp.tasks.export import export_instances

    task = get_task(args.task)
    try:
        instances = store.load_instances(args.task, args.split)
    except KeyError as exc:  # an unknown split
        raise UsageError(str(exc.args[0])) from exc
    if not instances:
        raise UsageError(f"{args.task} has no instances in split {args.split!r}")
    try:
        files = export_instances(task, instances, args.split, Path(args.out), args.fmt)
    except ImportError as exc:  # parquet without pyarrow
        raise UsageError(str(exc)) from exc
    print(f"{files.count} instances -> {files.instances}")
    print(f"{files.with_reference} references -> {files.references}")
    return EXIT_OK


# -- import-planbench -------------------------------------------------------------------------
@command(
    "import-planbench",
    "PlanBench's sets as PDDL families (planbench_<set>, problem file names kept, references by Fast Downward) "
    "and each of its result files as a recorded run judged by csp beside VAL's label",
    arg("root", metavar="DIR", help="a folder in PlanBench's llm_planning_analysis layout, e.g. ../shared/planbench"),
    arg("--sets", nargs="+", default=None, metavar="SET", help="only these sets (default: every set found)"),
    arg("--budget", type=float, default=2.0, metavar="S", help="A* with LM-cut budget per problem (default 2)"),
    arg("--runs", default="outputs/recorded/planbench", metavar="DIR",
        help="where the recorded runs go (default outputs/recorded/planbench)"),
    arg("--reuse", action="store_true", help="keep a family already imported from the same files (no re-solving)"),
)
def cmd_import_planbench(args: argparse.Namespace) -> int:
    from csp.recorded.agreement import agreement_lines
    from csp.recorded.planbench_import import import_planbench
    from csp.tasks.pddl.reader import PddlError

    if not args.budget > 0:
        raise UsageError(f"--budget must be a positive number of seconds, got {args.budget:g}")
    try:
        imports, runs = import_planbench(Path(args.root), args.sets, args.budget, Path(args.runs), progress,
                                         echo=print, reuse=args.reuse)
    except PddlError as exc:
        raise UsageError(str(exc)) from exc
    for line in agreement_lines(r.folder for r in runs if r.written or r.kept):
        print(line)
    for r in runs:
        if not (r.written or r.kept):
            print(f"{r.file}: {r.answers} records, none storing a response or an extracted plan: nothing to judge")
        elif r.no_instance:
            print(f"{r.file}: {len(r.no_instance)} answers to instances the set's problems lack "
                  f"({', '.join(map(str, r.no_instance[:5]))}{' ...' if len(r.no_instance) > 5 else ''}), left out")
    return EXIT_OK if any(i.report and i.report.imported for i in imports) else EXIT_FAIL


# -- new --------------------------------------------------------------------------------------
@command(
    "new",
    "create a task family from the water-jug template that works at once: its package csp/tasks/NAME/, "
    "spec tasks/NAME.yaml, conf conf/task/NAME.yaml and test tests/tasks/test_NAME.py",
    arg("name", metavar="NAME", help="the new task's name, a lower-case Python identifier (e.g. water_jugs)"),
    arg("--title", default=None, help="its display title (default: the name in title case)"),
)
def cmd_new(args: argparse.Namespace) -> int:
    from csp.cli.scaffold import project_root, scaffold

    created = scaffold(args.name, args.title)
    root = project_root()
    name = created.family.name
    print(f"created task {name} (class {created.family.class_name}) from the water-jug template:")
    for path in created.files:
        print(f"  {path.relative_to(root) if path.is_relative_to(root) else path}")
    print("next:")
    print(f"  python -m csp.tasks generate {name}                 # freeze tasks/{name}/instances/ with references")
    print(f"  python -m csp +task={name} model=oracle n=2")
    print(f"  python -m pytest tests/tasks/test_{name}.py")
    return EXIT_OK
