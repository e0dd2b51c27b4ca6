"""Every conf/method entry composes, validates and builds its method; ablations inherit csp's settings."""

import pytest
from hydra import compose, initialize_config_dir

from csp import schema
from csp.__main__ import CONF_DIR, settings_from
from csp.methods import build_method
from csp.methods.csp import CodeAsSymbolicPlanner
from csp.tasks.base import get_task

BASELINES = {"only_question": "OnlyQuestion", "code_answer": "CodeAnswer", "code_interpreter": "CodeInterpreter",
             "saycan": "SayCan", "hmas2": "HMAS2"}


def composed(*overrides: str):
    schema.register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return compose(config_name="config", overrides=["+task=gridworld", "model=oracle", *overrides])


@pytest.mark.parametrize("name", sorted(BASELINES))
def test_baseline_configs_build_their_method(name):
    settings = settings_from(composed(f"method={name}"))
    method = build_method(settings.method.params(), get_task("gridworld"))
    assert type(method).__name__ == BASELINES[name]


@pytest.mark.parametrize(("name", "changed"), [("csp_no_checker", {"use_checker": False}),
                                               ("csp_no_complexity", {"use_complexity": False}),
                                               ("csp_paper_scorer", {"scorer": "paper"})])
def test_ablations_are_csp_with_one_setting_changed(name, changed):
    settings = settings_from(composed(f"method={name}"))
    method = build_method(settings.method.params(), get_task("gridworld"))
    assert isinstance(method, CodeAsSymbolicPlanner) and method.max_rounds == 3
    for key, value in changed.items():
        assert getattr(method, key) == value
    others = {"use_checker": True, "use_complexity": True, "scorer": "ast"}
    for key, value in others.items():
        if key not in changed:
            assert getattr(method, key) == value


@pytest.mark.parametrize("rounds", [1, 2, 3, 4, 5])
def test_rounds_sweep_overrides_max_rounds(rounds):
    settings = settings_from(composed("method=csp_no_checker", f"method.max_rounds={rounds}"))
    assert build_method(settings.method.params(), get_task("gridworld")).max_rounds == rounds


def test_step_limits_are_read_per_task():
    settings = settings_from(composed("method=saycan"))
    params = settings.method.params()
    assert build_method(params, get_task("gridworld")).max_steps == params["max_steps"]["gridworld"]
    assert build_method({**params, "max_steps": {"default": 7}}, get_task("boxnet")).max_steps == 7
