"""`python -m csp +task=<task> model=<model> method=<method>`: compose the config, run, summarise.

Overrides are checked before Hydra starts, so the mistakes users make (no task, an unknown task,
model or method, a malformed override, a missing API key) end in one line and exit code 2.

Exit codes: 0 every selected instance has a result (or the budget cap stopped the run as asked);
2 a usage error, or a fatal fault (a rejected key, an exhausted quota, an unknown model) halted the
run; 3 some instances met infrastructure faults and have no result: the last line gives the
command that resumes the run (in a multirun sweep, the highest code of its jobs); 130 Ctrl-C stopped
it: one line says what finished and gives the command that resumes it.
"""

from __future__ import annotations

import logging
import os
import sys
from pathlib import Path
from typing import Any, NoReturn

from csp.conf import CONF_DIR
from csp.errors import EXIT_INTERRUPTED, EXIT_NOT_EVALUATED, EXIT_USAGE, UsageError
from csp.run.compose import group_options, settings_from
from csp.run.folder import FolderRecord, check_writable, discard, folder_of

GROUPS = ("task", "model", "method", "experiment", "optimizer")

# The exit code of each Hydra job of this process (a sweep runs several), read by `hydra_command`.
_job_exit_codes: list[int] = []
# The bill of each job under runner.estimate=true, totalled by `hydra_command` after a sweep.
_bills: list[Any] = []
# The run folder as it was before Hydra wrote into it (single runs), so a run failing at start leaves it so.
_folder_before: list[FolderRecord] = []


# Hydra's own flags that take the next word as their value (`--cfg hydra`, `-cn other`).
_FLAGS_WITH_VALUE = {"--cfg", "-c", "--package", "-p", "--config-path", "-cp", "--config-name", "-cn",
                     "--config-dir", "-cd", "--experimental-rerun"}


def hydra_overrides(argv: list[str]) -> list[str]:
    """The overrides in a Hydra command line, without its flags and their values."""
    overrides: list[str] = []
    skip = False
    for arg in argv:
        if skip:
            skip = False
        elif arg.startswith("-"):
            skip = arg in _FLAGS_WITH_VALUE
        else:
            overrides.append(arg)
    return overrides


def preflight(argv: list[str], config_name: str = "config") -> None:
    """Reject malformed overrides and unknown config names before Hydra prints a traceback."""
    from hydra.core.override_parser.overrides_parser import OverridesParser
    from hydra.errors import OverrideParseException

    overrides = hydra_overrides(argv)
    try:
        parsed = OverridesParser.create().parse_overrides(overrides)
    except OverrideParseException as exc:
        raise UsageError(f"malformed override: {str(exc).splitlines()[0]}") from None
    chosen: dict[str, list[str]] = {}
    for override in parsed:
        key = override.key_or_group
        if key not in GROUPS:
            continue
        if override.is_sweep_override():
            values = [str(v) for v in override.sweep_string_iterator()]
        else:
            values = [str(override.value())]
        chosen[key] = values
        options = group_options(key)
        for value in values:
            if value not in options:
                raise UsageError(f"unknown {key} {value!r}; choose one of: {', '.join(options)}")
    if "task" not in chosen and "experiment" not in chosen:
        raise UsageError(f"no task chosen: add +task=NAME, one of: {', '.join(group_options('task'))}")
    launcher_check(parsed)
    compose_check(parsed, config_name)
    multirun = any(a in {"-m", "--multirun"} for a in argv)
    folder = folder_of(overrides, multirun=multirun)
    check_writable(folder, "hydra.sweep.dir" if multirun else "hydra.run.dir")
    _folder_before.clear()
    if not multirun and folder_is_exact(overrides):
        _folder_before.append(FolderRecord.of(folder))


def folder_is_exact(overrides: list[str]) -> bool:
    """Whether `hydra.run.dir` is given without interpolations, so the folder is known before Hydra starts."""
    given = [o.split("=", 1)[1] for o in overrides if o.split("=", 1)[0] == "hydra.run.dir"]
    return bool(given) and "${" not in given[-1]


def launcher_check(parsed: list[Any]) -> None:
    """A launcher config whose Hydra plugin is not installed: the extra to install, in one line."""
    import importlib.util

    plugins = {"slurm": ("hydra_plugins.hydra_submitit_launcher", "slurm", "hydra-submitit-launcher")}
    for override in parsed:
        if override.key_or_group != "hydra/launcher":
            continue
        value = str(override.value())
        if value in plugins:
            module, extra, package = plugins[value]
            try:
                found = importlib.util.find_spec(module) is not None
            except ModuleNotFoundError:  # the hydra_plugins namespace itself is absent
                found = False
            if not found:
                raise UsageError(f"hydra/launcher={value} needs {package}: pip install -e '.[{extra}]'")


def compose_check(parsed: list[Any], config_name: str = "config") -> None:
    """Compose the config once (first value of each sweep) so bad keys fail here, in one line."""
    from hydra import compose

    from csp.run.compose import conf_composer
    from csp.run.schema import register

    register()
    single = []
    for override in parsed:
        if override.key_or_group.startswith("hydra"):
            continue
        text = override.input_line
        if override.is_sweep_override():
            first = next(iter(override.sweep_string_iterator()))
            text = f"{override.get_key_element()}={first}"
        single.append(text)
    try:
        with conf_composer():
            compose(config_name=config_name, overrides=single)
    except Exception as exc:  # Hydra's composition errors are several lines; keep the first
        raise UsageError(f"bad override: {str(exc).splitlines()[0]}") from None


def run(cfg: Any) -> float:
    """The Hydra job: evaluate, write the summary, print it; returns the strict success rate."""
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    from csp.faults import describe_counts
    from csp.lm import MissingAPIKey, check_credentials, describe
    from csp.lm.check import check_run_models
    from csp.methods import UnknownMethod
    from csp.methods.planning import MethodDoesNotApply, method_refusal
    from csp.provenance import assignment
    from csp.run.evaluation import Evaluation, RunInterrupted
    from csp.run.summary import write_summary
    from csp.tasks.base import UnknownTask
    from csp.tasks.store import SpecError

    out_dir = Path(HydraConfig.get().runtime.output_dir)
    try:
        settings = settings_from(cfg)
        refused = method_refusal(settings.method.params(), settings.task.name, settings.variant)
        if refused:
            raise MethodDoesNotApply(refused)
        if settings.runner.estimate or settings.runner.estimate_from:
            return estimate(settings)
        # A missing key first: it needs no look into LiteLLM's model map (seconds to load on a busy machine).
        check_credentials([settings.model, *settings.roles.values()])
        for line in check_run_models(settings):  # before any instance: parameters, names, prices
            print(line, file=sys.stderr)
        evaluation = Evaluation(settings, out_dir, echo=lambda m: print(m, file=sys.stderr))
    except MethodDoesNotApply as exc:
        undo_start(out_dir)
        if HydraConfig.get().mode == RunMode.MULTIRUN:
            # A sweep crosses every task with every method; a cell whose method needs what its task lacks is
            # skipped with the reason, where a single run of it is a usage error.
            print(f"skipped: {exc}", file=sys.stderr)
            return float("nan")
        print(f"error: {exc}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE) from None
    except (UsageError, MissingAPIKey, SpecError, UnknownTask, UnknownMethod, ValueError) as exc:
        undo_start(out_dir)
        print(f"error: {exc}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE) from None
    except KeyboardInterrupt:
        undo_start(out_dir)
        print("interrupted before the first instance started: nothing was recorded", file=sys.stderr)
        raise SystemExit(EXIT_INTERRUPTED) from None
    print(f"{settings.task.name}: {len(evaluation.instances)} instances, method {evaluation.method_label}, "
          f"model {describe(settings.model)}, roles {assignment(evaluation.role_models)} -> {out_dir}",
          file=sys.stderr)
    if evaluation.loaded_s:
        print("loaded once before the first instance: "
              + ", ".join(f"{what} {seconds:.2f} s" for what, seconds in evaluation.loaded_s.items()), file=sys.stderr)
    try:
        records = evaluation.run()
    except RunInterrupted as stop:
        print(f"interrupted: {stop.describe()}, recorded in {out_dir}; resume with: {resume_command(out_dir)}",
              file=sys.stderr)
        raise SystemExit(EXIT_INTERRUPTED) from None
    except OSError as exc:  # the folder turned unwritable (full disk, read-only): what was recorded stays
        print(f"error: cannot write {exc.filename or out_dir}: {exc.strerror}; what was recorded stays in "
              f"{out_dir}, resume with: {resume_command(out_dir)}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE) from None
    end = evaluation.end
    title = f"{settings.task.name} · {evaluation.method_label} · {assignment(evaluation.role_models)} ({settings.split})"
    text = write_summary(out_dir, records, title=title, oracle=evaluation.is_oracle, program=settings.method.program,
                         method_label=evaluation.method_label, roles=evaluation.role_models,
                         loaded=evaluation.loaded_program, end=end)
    resume = resume_command(out_dir)
    if end.halted_by is not None:  # one line, and nothing recorded is lost: the same command resumes
        print(f"error: run halted: {end.halted_by.message}; {len(records)} instances recorded in {out_dir}, "
              f"resume with: {resume}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE)
    print(text)
    if end.not_evaluated:
        print(f"{sum(end.not_evaluated.values())} instances not evaluated "
              f"({describe_counts(end.not_evaluated)}): resume with: {resume}",
              file=sys.stderr)
        _job_exit_codes.append(EXIT_NOT_EVALUATED)
    evaluated = [r for r in records if r.evaluated]
    return sum(r.success_strict for r in evaluated) / max(len(evaluated), 1)


def undo_start(out_dir: Path) -> None:
    """A run that failed before its first instance leaves its folder as it found it."""
    record = next((r for r in _folder_before if r.path == out_dir.absolute()), None)
    if record is not None:
        record.restore()
    else:  # a folder named with an interpolation (the default): removed when it holds nothing of a run
        discard(out_dir)


def estimate(settings: Any) -> float:
    """`runner.estimate=true`: print this run's bill and call no model (a sweep's total follows its last cell)."""
    from csp.run.bill import estimate_run
    from csp.run.labels import method_label

    bill = estimate_run(settings, f"{settings.task.name} · {method_label(settings.method.params())} · {settings.model.id}")
    print("\n".join(bill.lines()))
    _bills.append(bill)
    return 0.0


def resume_command(out_dir: Path) -> str:
    """The command that continues this job in its own folder."""
    import shlex

    from hydra.core.hydra_config import HydraConfig

    overrides = [o for o in HydraConfig.get().overrides.task if not o.startswith("hydra.run.dir=")]
    return shlex.join(["python", "-m", "csp", *overrides, f"hydra.run.dir={out_dir}"])


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if any(a in {"-h", "--help"} for a in argv):
        print(__doc__.split("\n\n")[0])
        print(f"tasks: {', '.join(group_options('task'))}\nmodels: {', '.join(group_options('model'))}\n"
              f"methods: {', '.join(group_options('method'))}")
        return 0
    return hydra_command(run, "config", argv)


def hydra_command(job: Any, config_name: str, argv: list[str]) -> int:
    """Check the command line, then run `job` as the Hydra app of `conf/<config_name>.yaml`."""
    try:
        return _hydra_command(job, config_name, argv)
    except KeyboardInterrupt:  # before the job began (the job reports its own): nothing was recorded
        print("\ninterrupted before the run started: nothing was recorded", file=sys.stderr)
        return EXIT_INTERRUPTED


def _hydra_command(job: Any, config_name: str, argv: list[str]) -> int:
    try:
        preflight(argv, config_name=config_name)
    except UsageError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    import hydra

    from csp.lm import keep_litellm_offline
    from csp.run.schema import register

    keep_litellm_offline()  # before anything of the job can import LiteLLM
    register()
    logging.getLogger("LiteLLM").setLevel(logging.WARNING)
    entry = hydra.main(config_path=str(CONF_DIR), config_name=config_name, version_base="1.3")(job)
    sys.argv = [sys.argv[0], *argv]
    _job_exit_codes.clear()
    _bills.clear()
    try:
        entry()
    except SystemExit as stop:  # a job's one-line refusal (2) or an interrupt (130): the code is the answer
        if isinstance(stop.code, int) and stop.code:
            return stop.code
        raise
    if len(_bills) > 1:
        from csp.run.bill import total_lines

        print("\n".join(total_lines(_bills)))
    return max(_job_exit_codes, default=0)


def exit_process(code: int) -> NoReturn:
    """Leave the process with `code`; after Ctrl-C at once, since worker threads may still be inside LM calls
    (their instances are not recorded and run again on resume) and the interpreter would wait for them."""
    if code == EXIT_INTERRUPTED:
        sys.stdout.flush()
        sys.stderr.flush()
        logging.shutdown()
        os._exit(code)
    raise SystemExit(code)


if __name__ == "__main__":
    exit_process(main())
