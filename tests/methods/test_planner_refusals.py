"""A code-planning method asked to run where it does not apply ends in one line and exit 2 (a sweep skips the cell)."""

from __future__ import annotations

import pytest

from csp.cli import run as cli


@pytest.mark.parametrize(("argv", "says"), [
    (["+task=boxnet", "method=llm_pddl"], "llm_pddl needs a PDDL encoding of the task; boxnet ships none"),
    (["+task=path_drones", "method=tos"], "tos needs a finite set of actions per state"),
    (["+task=shape_formation", "method=genplan"], "genplan needs a discrete task"),
    (["+task=gridworld", "method=autotos", "variant=mystery"], "autotos runs with the plain prompt only"),
])
def test_a_method_that_does_not_apply_is_one_line_and_exit_2(argv, says, tmp_path, capsys):
    assert cli.main([*argv, "model=oracle", f"hydra.run.dir={tmp_path / 'run'}"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: ") and says in err, err


def test_a_sweep_skips_the_cell_that_does_not_apply_and_runs_the_rest(tmp_path, capsys):
    sweep = tmp_path / "sweep"
    argv = ["-m", "+task=path_racecars", "method=tos,only_question", "model=oracle", "n=1", "runner.progress=false",
            f"hydra.sweep.dir={sweep}", "hydra.sweep.subdir=${method.name}"]
    assert cli.main(argv) == 0
    err = capsys.readouterr().err
    assert "skipped: tos needs a finite set of actions per state; path_racecars's" in err
    assert not (sweep / "tos" / "results.jsonl").exists()  # nothing of the skipped cell was evaluated
    assert (sweep / "only_question" / "results.jsonl").read_text().count("\n") == 1
