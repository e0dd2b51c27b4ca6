"""`python -m csp`: the mistakes users make end in one line on stderr and exit code 2, before Hydra starts."""

from __future__ import annotations

import pytest

from csp.cli import run as cli


@pytest.mark.parametrize(("argv", "says"), [
    (["model=oracle"], "no task chosen: add +task=NAME"),
    (["+task=nosuchtask"], "unknown task 'nosuchtask'"),
    (["+task=gridworld", "model=nosuchmodel"], "unknown model 'nosuchmodel'"),
    (["+task=gridworld", "method=nosuchmethod"], "unknown method 'nosuchmethod'"),
    (["+task=gridworld", "n=[1,"], "malformed override"),
    (["+task=gridworld", "runner.nosuchkey=1"], "bad override"),
])
def test_a_mistake_is_one_line_and_exit_2(argv: list[str], says: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: ") and says in err, err


def test_help_lists_the_choices(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["--help"]) == 0
    out = capsys.readouterr().out
    assert "gridworld" in out and "oracle" in out and "saycan" in out


def test_hydra_flags_and_their_values_are_not_overrides() -> None:
    assert cli.hydra_overrides(["--cfg", "job", "+task=gridworld", "-m", "n=2"]) == ["+task=gridworld", "n=2"]
