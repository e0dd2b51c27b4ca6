"""Every kind of bad input a user meets, in one table: one line on stderr, no traceback, exit 2 (130 for an
interrupt), and nothing a run folder already recorded is lost or changed (a folder a run failing at start
made is gone again).

The commands run in this process (`main(argv)` of each command line), so the table shares one warm
interpreter; the recorded run they meet is made once, by the run command itself, with the oracle.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

import pytest

from csp.cli import report as report_cli
from csp.cli import run as run_cli
from csp.cli import tasks as tasks_cli
from csp.methods import build_method
from csp.provenance import ProgramProvenance, RoleModel
from csp.tasks.base import get_task
from csp.testing.locks import hold_lock, release_lock

ROOT = Path(__file__).resolve().parents[2]
QUIET = ["runner.progress=false"]
# The run's announcements: what it will do, what it resumes, what it loaded first. Every other line is a
# message the table counts.
ANNOUNCED = (" instances, method ", "resuming: ", "loaded once before the first instance: ")


def run_main(argv: list[str]) -> int:
    return run_cli.main([*argv, *QUIET]) if argv and argv[0] != "--help" else run_cli.main(argv)


def optimize_main(argv: list[str]) -> int:
    from csp.optimize.__main__ import run

    return run_cli.hydra_command(run, "optimize", argv)


COMMANDS: dict[str, Callable[[list[str]], int]] = {
    "run": run_main, "tasks": tasks_cli.main, "report": report_cli.main, "optimize": optimize_main}


@pytest.fixture(scope="module")
def recorded(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished oracle run of two gridworld instances, as `python -m csp` writes it."""
    folder = tmp_path_factory.mktemp("recorded") / "run"
    assert run_main(["+task=gridworld", "ids=[t1_00,t1_01]", f"hydra.run.dir={folder}"]) == 0
    assert len((folder / "results.jsonl").read_text().splitlines()) == 2
    return folder


@contextmanager
def read_only(folder: Path) -> Iterator[None]:
    """`folder` unwritable even for the superuser (immutable), else by its mode."""
    if os.geteuid() == 0:
        subprocess.run(["chattr", "+i", str(folder)], check=True)
        try:
            yield
        finally:
            subprocess.run(["chattr", "-i", str(folder)], check=True)
    else:
        folder.chmod(0o555)
        try:
            yield
        finally:
            folder.chmod(0o755)


def program_for(task: str, path: Path) -> Path:
    """A program.json compiled (as csp.optimize records it) for `task`."""
    build_method({"name": "csp", "kind": "csp"}, get_task(task)).save(str(path))
    state = json.loads(path.read_text())
    real = RoleModel(id="gpt4o", name="openai/gpt-4o", oracle=False)
    state["provenance"] = ProgramProvenance(
        task=task, method="csp", split="train", roles={"task": real, "check": real, "steer": real},
        proposer="none", optimizer="bootstrap", created=datetime(2026, 1, 2, tzinfo=UTC)).model_dump(mode="json")
    path.write_text(json.dumps(state))
    return path


@dataclass
class Case:
    """One kind of bad input: the command and its words ({run}: a copy of the recorded run, {new}: a folder
    not made yet, {tmp}: a scratch folder), what the one line says, the exit code."""

    kind: str
    command: str
    args: list[str]
    says: str
    code: int = 2
    setup: Callable[[Path, pytest.MonkeyPatch], None] | None = None
    read_only: bool = False
    appends: bool = False  # the case finishes instances before it stops: results only grow
    env: dict[str, str] = field(default_factory=dict)


def missing_start(tmp: Path, _: pytest.MonkeyPatch) -> None:
    text = (ROOT / "tasks" / "gridworld" / "instances" / "t1_00.yaml").read_text()
    kept = [line for line in text.splitlines() if not line.startswith("start:")]
    (tmp / "no_start.yaml").write_text("\n".join(kept) + "\n")


def interrupt_second_collect(_: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from csp.run import scheduler

    collect = scheduler.ThreadBackend.collect
    calls = {"n": 0}

    def collect_then_interrupt(self: scheduler.ThreadBackend, pending: list) -> tuple:
        calls["n"] += 1
        if calls["n"] == 2:
            raise KeyboardInterrupt  # what Ctrl-C raises in the main thread while it waits
        return collect(self, pending)

    monkeypatch.setattr(scheduler.ThreadBackend, "collect", collect_then_interrupt)


def interrupt_at_start(_: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def stop(*_args: object, **_kwargs: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(run_cli, "preflight", stop)


def in_tmp(tmp: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp)  # the default folder, outputs/<task>/<method>/<model>/<time>, lands here


def hold_the_lock(tmp: Path, _: pytest.MonkeyPatch) -> None:
    HELD.append(hold_lock(tmp / "run"))


def no_openai_key(_: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)


def gridworld_program(tmp: Path, _: pytest.MonkeyPatch) -> None:
    program_for("gridworld", tmp / "program.json")


def a_file(tmp: Path, _: pytest.MonkeyPatch) -> None:
    (tmp / "a_file").write_text("not a folder\n")
    (tmp / "plan.txt").write_text("no plan here\n")
    (tmp / "empty").mkdir()


HELD: list[subprocess.Popen[str]] = []
RUN = ["+task=gridworld", "hydra.run.dir={run}"]
NEW = ["+task=gridworld", "hydra.run.dir={new}"]

CASES = [
    # The run command: overrides refused before Hydra starts.
    Case("no task", "run", ["model=oracle", "hydra.run.dir={new}"], "no task chosen: add +task=NAME"),
    Case("unknown task", "run", ["+task=nosuchtask", "hydra.run.dir={new}"], "unknown task 'nosuchtask'"),
    Case("unknown model", "run", [*NEW, "model=nosuchmodel"], "unknown model 'nosuchmodel'"),
    Case("unknown method", "run", [*NEW, "method=nosuchmethod"], "unknown method 'nosuchmethod'"),
    Case("unknown experiment", "run", [*NEW, "experiment=nosuch"], "unknown experiment 'nosuch'"),
    Case("malformed override", "run", [*NEW, "n=[1,"], "malformed override"),
    Case("unknown setting", "run", [*NEW, "runner.nosuchkey=1"], "bad override"),
    Case("SLURM launcher without its extra", "run", [*NEW, "hydra/launcher=slurm", "-m"],
         "pip install -e '.[slurm]'"),
    Case("read-only new run folder", "run", ["+task=gridworld", "hydra.run.dir={run}/new"],
         "is not writable", read_only=True),
    Case("read-only run folder resumed", "run", RUN, "is not writable", read_only=True),
    Case("run folder under a file", "run", ["+task=gridworld", "hydra.run.dir={tmp}/a_file/run"],
         "is a file, not a folder", setup=a_file),
    # The run command: settings refused before the first instance.
    Case("n=0", "run", [*NEW, "n=0"], "invalid config: n: Input should be greater than or equal to 1"),
    Case("ids=[]", "run", [*NEW, "ids=[]"], "ids=[] selects no instance"),
    Case("tiers=[]", "run", [*NEW, "tiers=[]"], "tiers=[] selects no instance"),
    Case("ids=[] in the default folder", "run", ["+task=gridworld", "ids=[]"], "ids=[] selects no instance",
         setup=in_tmp),
    Case("unknown instance id", "run", [*NEW, "ids=[t9_99]"], "unknown instance ids: t9_99"),
    Case("unknown tier", "run", [*NEW, "tiers=[99]"], "unknown tiers: [99]"),
    Case("unknown split", "run", [*NEW, "split=validation"], "has no split 'validation'; choose one of: test"),
    Case("unknown variant", "run", [*NEW, "variant=nosuch"], "invalid config: variant"),
    Case("saycan under a variant", "run", [*NEW, "method=saycan", "variant=mystery"],
         "method saycan plans step by step"),
    Case("hmas2 under a variant", "run", [*NEW, "method=hmas2", "variant=mystery"],
         "method hmas2 plans step by step"),
    Case("a parameter the method does not take", "run", [*NEW, "+method.nosuch=1"], "does not take nosuch"),
    Case("concurrency 0", "run", [*NEW, "runner.concurrency=0"], "invalid config: runner.concurrency"),
    Case("unknown backend", "run", [*NEW, "runner.backend=nosuch"], "invalid config: runner.backend"),
    Case("missing API key", "run", [*NEW, "model=gpt4o"], "OPENAI_API_KEY", setup=no_openai_key),
    Case("program file missing", "run", [*NEW, "method.program={tmp}/nosuch.json"], "cannot read"),
    Case("program not JSON", "run", [*NEW, "method.program={tmp}/plan.txt"], "is not a compiled program",
         setup=a_file),
    Case("program compiled for another task", "run",
         ["+task=blocksworld", "hydra.run.dir={new}", "method.program={tmp}/program.json"],
         "was compiled for task gridworld, this run is blocksworld", setup=gridworld_program),
    # The run command: a folder that holds another run, or is in use.
    Case("resume with another method", "run", [*RUN, "method=code_answer"],
         "method csp there, code_answer now; resume it with method=csp"),
    Case("resume with another task", "run", ["+task=blocksworld", "hydra.run.dir={run}"],
         "holds results of the gridworld benchmark"),
    Case("resume with another variant", "run", [*RUN, "variant=mystery"], "variant plain there, mystery now"),
    Case("resume with another seed", "run", [*RUN, "seed=7"], "seed 0 there, 7 now"),
    Case("a second run on a folder in use", "run", RUN, "is in use by another run (pid", setup=hold_the_lock),
    # The run command: interrupts.
    Case("Ctrl-C mid-run", "run", [*RUN, "ids=[t1_00,t1_01,t1_02,t1_03]", "runner.concurrency=1"],
         "interrupted: 3 of 4 instances finished (1 in flight were dropped", code=130, appends=True,
         setup=interrupt_second_collect),
    Case("Ctrl-C at start", "run", NEW, "interrupted before the run started: nothing was recorded", code=130,
         setup=interrupt_at_start),
    # The optimiser shares the run's command line.
    Case("optimize: unknown optimizer", "optimize", [*NEW, "optimizer=nosuch"], "unknown optimizer 'nosuch'"),
    Case("optimize: read-only folder", "optimize", ["+task=gridworld", "hydra.run.dir={run}"], "is not writable",
         read_only=True),
    # The tasks command.
    Case("tasks: unknown task", "tasks", ["show", "nosuchtask", "t1_00"], "nosuchtask"),
    Case("tasks: unknown instance", "tasks", ["show", "gridworld", "t9_99"], "t9_99"),
    Case("tasks: instance YAML missing a field", "tasks", ["show", "gridworld", "{tmp}/no_start.yaml"],
         "start: Field required", setup=missing_start),
    Case("tasks: export an unknown split", "tasks", ["export", "gridworld", "--split", "validation",
                                                    "--out", "{new}"], "has no split 'validation'"),
    Case("render: unreadable answer", "tasks", ["render", "gridworld", "t1_00", "{tmp}/plan.txt", "-o", "{tmp}/p.png"],
         "is not a gridworld plan", setup=a_file),
    Case("render: --gif to a .png", "tasks", ["render", "path_drones", "t1_00", "--gif", "-o", "{tmp}/plan.png"],
         "name the output"),
    Case("render: unknown picture format", "tasks", ["render", "path_drones", "t1_00", "-o", "{tmp}/plan.txt"],
         "cannot write a picture named"),
    # The report command.
    Case("report: no such path", "report", ["{tmp}/nosuch"], "no such path"),
    Case("report: a folder without runs", "report", ["{tmp}/empty"], "no run folders", setup=a_file),
    Case("report: output is a file", "report", ["{run}", "-o", "{tmp}/a_file"], "cannot write to", setup=a_file),
]


def snapshot(folder: Path) -> dict[str, bytes]:
    """Every file a run recorded (left out: Hydra's job log, which appends, and the lock, which names its holder)."""
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.suffix != ".log" and p.name != "run.lock"}


def test_the_table_has_at_least_forty_kinds() -> None:
    assert len({case.kind for case in CASES}) == len(CASES) >= 40


@pytest.mark.parametrize("case", CASES, ids=[case.kind for case in CASES])
def test_bad_input_is_one_line_and_loses_nothing(case: Case, recorded: Path, tmp_path: Path,
                                                 monkeypatch: pytest.MonkeyPatch,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp_path / "run"
    shutil.copytree(recorded, run)
    new = tmp_path / "new"
    for key, value in case.env.items():
        monkeypatch.setenv(key, value)
    if case.setup is not None:
        case.setup(tmp_path, monkeypatch)
    before = snapshot(run)
    argv = [arg.format(run=run, new=new, tmp=tmp_path) for arg in case.args]
    capsys.readouterr()
    try:
        if case.read_only:
            with read_only(run):
                code = COMMANDS[case.command](argv)
        else:
            code = COMMANDS[case.command](argv)
    finally:
        while HELD:
            release_lock(HELD.pop())
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if line.strip() and not any(a in line for a in ANNOUNCED)]
    assert code == case.code, err
    assert len(lines) == 1 and case.says in lines[0], err
    assert "Traceback" not in err
    after = snapshot(run)
    if case.appends:  # instances finished before the interrupt were added; nothing before them changed
        assert after["results.jsonl"].startswith(before["results.jsonl"])
        # The resumed run's own files: its new transcripts, Hydra's record of its command line.
        kept = [k for k in before if k != "results.jsonl" and not k.startswith(".hydra/")]
        assert {k: after[k] for k in kept} == {k: before[k] for k in kept}
    else:
        assert after == before
    assert not new.exists(), "a command that failed at start left a folder behind"
    assert not (tmp_path / "outputs").exists(), "a run that failed at start left its default folder behind"
