"""Every conf/method entry composes, validates and builds its method; ablations inherit csp's settings."""

import pytest
from hydra import compose, initialize_config_dir

from csp.cli.run import CONF_DIR, settings_from
from csp.methods import build_method
from csp.methods.csp import CodeAsSymbolicPlanner
from csp.run import schema
from csp.run.labels import UPPER_BOUND, method_label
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


@pytest.mark.parametrize("kind", ["saycan", "hmas2"])
def test_without_a_configured_limit_a_step_wise_method_takes_the_tasks_own(kind):
    # The shipped per-task tables are the tasks' own limits, so a table naming no task changes nothing.
    table = settings_from(composed(f"method={kind}")).method.params()["max_steps"]
    for name in ("boxlift", "gridworld", "path_drones", "pddl_gripper"):
        task = get_task(name)
        assert build_method({"name": kind, "kind": kind}, task).max_steps == task.step_limit
        assert table.get(name, table["default"]) == task.step_limit


def label(*overrides: str) -> str:
    return method_label(settings_from(composed(*overrides)).method.params())


@pytest.mark.parametrize(("overrides", "expected"), [
    ((), "csp"),
    (("method.use_checker=false",), "csp_no_checker"),  # exactly the named ablation's settings: its name
    (("method=csp_no_checker",), "csp_no_checker"),
    (("method.use_complexity=false",), "csp_no_complexity"),
    (("method.scorer=paper",), "csp_paper_scorer"),
    (("method.use_checker=false", "method.use_complexity=false"), "csp[use_checker=false,use_complexity=false]"),
    (("method=csp_no_checker", "method.max_rounds=5"), "csp[max_rounds=5,use_checker=false]"),
    (("method.max_rounds=1",), "csp[max_rounds=1]"),
    (("method.checker_attempts=1",), "csp[checker_attempts=1]"),
    (("method.timeout_s=10",), "csp[timeout_s=10]"),
    (("method.max_rounds=3",), "csp"),  # csp's own value is no change
    (("+method.checker=llm",), "csp"),  # nor is the constructor's default spelled out
    (("method=saycan", "method.k=3"), "saycan[k=3]"),
    (("method=saycan", "method.max_steps.gridworld=7"), "saycan[max_steps.gridworld=7]"),
    (("method=code_answer",), "code_answer"),
    (("method=code_answer", "method.allow_oracle_program=true"), "code_answer"),  # a permission, not behaviour
])
def test_every_behaviour_changing_override_is_in_the_label(overrides, expected):
    assert label(*overrides) == expected


@pytest.mark.parametrize("overrides", [("method=csp_validator_feedback",), ("+method.checker=validator",),
                                       ("method=csp_no_checker", "+method.checker=validator"),
                                       ("method=csp_validator_feedback", "method.max_rounds=5")])
def test_the_validator_upper_bound_is_labelled_as_such_however_chosen(overrides):
    text = label(*overrides)
    assert text.endswith(f" ({UPPER_BOUND})") and not text.startswith("csp ")


def test_a_loaded_program_is_part_of_the_label():
    config = settings_from(composed("method.max_rounds=1")).method.params()
    assert method_label(config, program_tag="bootstrap@0123abcd") == "csp[max_rounds=1,program=bootstrap@0123abcd]"
    assert method_label({"name": "only_question", "kind": "only_question"}, program_tag="gepa@ff") == \
        "only_question[program=gepa@ff]"
