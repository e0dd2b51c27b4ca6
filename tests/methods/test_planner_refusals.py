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
