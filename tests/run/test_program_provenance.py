"""Compiled programs carry their provenance: an oracle-compiled (or unrecorded) program never enters a run
of real models unless forced, a run that loaded one says which, and a file that is not a program stops
the run in one line."""

import json
import subprocess
import sys
from datetime import UTC, datetime
from pathlib import Path

import pytest
from runner_support import settings_for

from csp.methods import build_method
from csp.provenance import LoadedProgram, ProgramError, ProgramProvenance, RoleModel, check_program_roles
from csp.run.evaluate import Evaluator
from csp.run.evaluation import Evaluation
from csp.run.results import ResultRecord
from csp.run.summary import write_summary
from csp.tasks.base import get_task

ROOT = Path(__file__).resolve().parents[2]
TASK = get_task("gridworld")
ORACLE = RoleModel(id="oracle", name="oracle", oracle=True)
LOCAL = RoleModel(id="local", name="openai/local-model", oracle=False)
# The check role is a real model, but one round never calls it: the run stays offline.
REAL_CHECK = ["+task=gridworld", "model=oracle", "model.check=local", "method.max_rounds=1", "n=1",
              "runner.progress=false"]


def compiled(path: Path, roles: dict[str, RoleModel] | None, *, kind: str = "csp") -> Path:
    """A program.json as csp.optimize writes it; `roles=None` writes one without provenance (older files)."""
    build_method({"name": kind, "kind": kind}, TASK).save(str(path))
    if roles is not None:
        state = json.loads(path.read_text())
        state["provenance"] = ProgramProvenance(
            task="gridworld", method=kind, split="train", roles=roles, proposer="none", optimizer="bootstrap",
            created=datetime(2026, 1, 2, tzinfo=UTC)).model_dump(mode="json")
        path.write_text(json.dumps(state))
    return path


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "csp", *args], cwd=ROOT, capture_output=True, text=True, timeout=300)


def test_an_oracle_compiled_program_stops_a_run_with_a_real_role_in_one_line(tmp_path):
    program = compiled(tmp_path / "program.json", {"task": ORACLE, "check": ORACLE, "steer": ORACLE})
    proc = run_cli(*REAL_CHECK, f"method.program={program}", f"hydra.run.dir={tmp_path / 'run'}")
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    [error] = [line for line in proc.stderr.splitlines() if line.startswith("error:")]
    assert "compiled with the oracle" in error and proc.stderr.rstrip().endswith(error)
    assert "method.allow_oracle_program=true" in error and "check role(s) are real models" in error
    assert not (tmp_path / "run" / "results.jsonl").exists()


def test_forcing_it_loads_it_and_the_summary_and_results_say_which_program(tmp_path):
    program = compiled(tmp_path / "program.json", {"task": ORACLE, "check": ORACLE, "steer": ORACLE})
    out = tmp_path / "run"
    evaluation = Evaluation(settings_for(*REAL_CHECK, f"method.program={program}",
                                         "method.allow_oracle_program=true"), out)
    evaluation.run()
    write_summary(out, evaluation.results.read(), title="t", oracle=evaluation.is_oracle,
                  method_label=evaluation.method_label, roles=evaluation.role_models, loaded=evaluation.loaded_program)
    [record] = [ResultRecord.model_validate_json(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert record.program is not None and record.program.path == str(program)
    assert record.program.provenance.oracle_roles == ["task", "check", "steer"]
    assert record.method_label.startswith("csp[max_rounds=1,program=bootstrap@")
    assert record.is_oracle and record.roles["check"].id == "local" and record.roles["task"].oracle
    summary = (out / "summary.md").read_text()
    assert str(program) in summary and "compiled by bootstrap on gridworld/train" in summary
    assert "**Oracle run**: the task, steer role(s)" in summary


def test_a_file_that_is_not_a_compiled_program_ends_in_one_line(tmp_path):
    report = tmp_path / "optimize.json"
    report.write_text(json.dumps({"task": "gridworld", "method": "csp", "dev_after": 1.0}))
    proc = run_cli("+task=gridworld", "model=oracle", "n=1", f"method.program={report}",
                   f"hydra.run.dir={tmp_path / 'run'}", "runner.progress=false")
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1
    assert "is not a compiled program" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.parametrize(("text", "message"), [("not json", "is not JSON"), ("[1, 2]", "not a compiled program"),
                                               ('{"metadata": {}}', "not a compiled program")])
def test_malformed_program_files_are_refused(tmp_path, text, message):
    path = tmp_path / "program.json"
    path.write_text(text)
    with pytest.raises(ProgramError, match=message):
        Evaluator(settings_for("+task=gridworld", "model=oracle", f"method.program={path}"))


def test_a_program_of_another_method_is_refused(tmp_path):
    program = compiled(tmp_path / "program.json", {"task": ORACLE, "check": ORACLE, "steer": ORACLE},
                       kind="code_answer")
    with pytest.raises(ProgramError, match="not a program of this method"):
        Evaluator(settings_for("+task=gridworld", "model=oracle", f"method.program={program}"))


@pytest.mark.parametrize(("roles", "overrides", "refused"), [
    ({"task": LOCAL, "check": ORACLE, "steer": LOCAL}, ["model=local"], "compiled with the oracle as check"),
    (None, ["model=local"], "does not record how it"),
    (None, ["model=oracle", "model.steer=local"], "does not record how it"),
    ({"task": ORACLE, "check": ORACLE, "steer": ORACLE}, ["model=oracle"], None),  # an oracle run may use it
    (None, ["model=oracle"], None),
    ({"task": LOCAL, "check": LOCAL, "steer": LOCAL}, ["model=local"], None),  # compiled with real models
])
def test_which_programs_a_run_may_load(tmp_path, roles, overrides, refused):
    program = compiled(tmp_path / "program.json", roles)
    settings = settings_for("+task=gridworld", *overrides, f"method.program={program}")
    if refused:
        with pytest.raises(ProgramError, match=refused):
            Evaluator(settings)
    else:
        evaluator = Evaluator(settings)
        assert evaluator.loaded_program is not None and evaluator.loaded_program.path == str(program)
        assert "program=" in evaluator.method_label


def test_resuming_with_another_program_at_the_same_path_is_refused(tmp_path):
    program = compiled(tmp_path / "program.json", {"task": ORACLE, "check": ORACLE, "steer": ORACLE})
    settings = settings_for("+task=gridworld", "model=oracle", f"method.program={program}")
    Evaluation(settings, tmp_path / "run")
    state = json.loads(program.read_text())
    state["task_llm"]["demos"] = [{"question": "q", "reasoning": "r", "program": "print(1)"}]
    program.write_text(json.dumps(state))
    with pytest.raises(ValueError, match="program_sha256"):
        Evaluation(settings, tmp_path / "run")


@pytest.mark.parametrize(("start", "refused"), [
    (ProgramProvenance(task="gridworld", method="csp", split="train", roles={"task": ORACLE, "check": ORACLE,
                       "steer": ORACLE}, proposer="none", optimizer="bootstrap", created=datetime(2026, 1, 1, tzinfo=UTC)),
     "compiled with the oracle as task, check, steer"),
    (None, "or the program it started from"),
])
def test_recompiling_with_real_models_does_not_launder_an_oracle_program(start, refused):
    """A program compiled by real models from a (forced) oracle or unrecorded start keeps that history."""
    made = ProgramProvenance(task="gridworld", method="csp", split="train",
                             roles={"task": LOCAL, "check": LOCAL, "steer": LOCAL}, proposer="local",
                             optimizer="mipro", created=datetime(2026, 1, 2, tzinfo=UTC),
                             started_from=LoadedProgram(path="first.json", sha256="0" * 64, provenance=start))
    loaded = LoadedProgram(path="second.json", sha256="1" * 64,
                           provenance=ProgramProvenance.model_validate_json(made.model_dump_json()))
    with pytest.raises(ProgramError, match=refused):
        check_program_roles(loaded, {"task": LOCAL, "check": LOCAL, "steer": LOCAL}, allow=False)
    check_program_roles(loaded, {"task": LOCAL, "check": LOCAL, "steer": LOCAL}, allow=True)
    assert "starting from first.json" in made.describe()
