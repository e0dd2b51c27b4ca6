"""Every result line names each role's model and the method label; any oracle role makes an oracle run."""

import pytest
from runner_support import settings_for

from csp.run.evaluate import Evaluator
from csp.run.evaluation import Evaluation
from csp.run.identity import run_identity


@pytest.mark.parametrize(("overrides", "oracle_roles"), [
    (["model=oracle"], ["task", "check", "steer"]),
    (["model=local", "model.task=oracle", "model.check=oracle", "model.steer=oracle"], ["task", "check", "steer"]),
    (["model=local", "model.check=oracle"], ["check"]),
    (["model=oracle", "model.steer=local"], ["task", "check"]),
    (["model=local"], []),
])
def test_a_run_is_an_oracle_run_when_any_role_is(overrides, oracle_roles):
    evaluator = Evaluator(settings_for("+task=gridworld", *overrides))
    assert [r for r, m in evaluator.role_models.items() if m.oracle] == oracle_roles
    assert evaluator.is_oracle is bool(oracle_roles)


def test_each_line_records_the_roles_the_label_and_when_it_finished(tmp_path):
    settings = settings_for("+task=gridworld", "model=oracle", "model.check=local", "method=csp_no_checker",
                            "method.max_rounds=1", "n=1", "runner.progress=false")
    [record] = Evaluation(settings, tmp_path).run()
    assert record.is_oracle and record.model == "oracle"
    assert {r: (m.id, m.oracle) for r, m in record.roles.items()} == \
        {"task": ("oracle", True), "check": ("local", False), "steer": ("oracle", True)}
    assert record.roles["check"].name == "openai/local-model"
    assert record.method == "csp_no_checker" and record.method_label == "csp[max_rounds=1,use_checker=false]"
    assert record.finished_at is not None and record.program is None


def test_resuming_with_another_role_model_is_refused(tmp_path):
    Evaluation(settings_for("+task=gridworld", "model=local"), tmp_path)
    assert run_identity(settings_for("+task=gridworld", "model=local", "model.check=oracle"))["model"]["check"]
    with pytest.raises(ValueError, match="another run"):
        Evaluation(settings_for("+task=gridworld", "model=local", "model.check=oracle"), tmp_path)
