"""Methods are found by the kind they register, and each declares which model role serves every predictor."""

import subprocess
import sys

import dspy
import pytest

from csp.methods import UnknownMethod, build_method, method_class, method_names, register_method, role_of
from csp.methods.csp import CodeAsSymbolicPlanner
from csp.tasks.base import get_task

TASK = get_task("gridworld")
KINDS = ["autotos", "code_answer", "code_answer_toolkit", "code_interpreter", "csp", "csp_toolkit", "genplan", "hmas2",
         "llm_pddl", "only_question", "saycan", "tos"]


def test_every_method_registers_its_kind():
    assert method_names() == KINDS
    assert method_class("csp") is CodeAsSymbolicPlanner


def test_an_unknown_kind_is_one_line_naming_the_known_ones():
    with pytest.raises(UnknownMethod) as caught:
        method_class("magic")
    assert str(caught.value) == f"unknown method kind 'magic'; known: {', '.join(KINDS)}"


def test_a_kind_registered_twice_is_refused():
    with pytest.raises(ValueError, match="two methods register the kind 'csp'"):
        register_method("csp")(type("Other", (dspy.Module,), {}))


@pytest.mark.parametrize("kind", KINDS)
def test_every_predictor_of_every_method_has_a_declared_role(kind):
    program = build_method({"name": kind, "kind": kind}, TASK)
    roles = {name: role_of(program, name) for name, _ in program.named_predictors()}
    assert roles and set(roles.values()) <= {"task", "check", "steer"}
    if kind.startswith("csp"):
        assert roles == {"task_llm": "task", "check_llm": "check", "steer_llm": "steer"}
    else:
        assert set(roles.values()) == {"task"}


def test_a_predictor_without_a_declared_role_is_refused():
    program = build_method({"name": "only_question", "kind": "only_question"}, TASK)
    with pytest.raises(ValueError, match="declares no role for its predictor 'extra'"):
        role_of(program, "extra")


def test_the_result_types_load_without_dspy():
    # Task modules read MethodResult (the released evaluation's texts); importing it must not load DSPy.
    code = "import sys, csp.methods.result; print('dspy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
