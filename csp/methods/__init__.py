"""Methods: CSP and the baselines, each a dspy.Module built by name from its config."""

from __future__ import annotations

import importlib
import inspect
from typing import Any

import dspy

from csp.tasks.base import Task

# kind -> (module, class); a new method is one module, one conf/method YAML and its tests.
METHODS: dict[str, tuple[str, str]] = {
    "csp": ("csp.methods.csp", "CodeAsSymbolicPlanner"),
    "only_question": ("csp.methods.only_question", "OnlyQuestion"),
    "code_answer": ("csp.methods.code_answer", "CodeAnswer"),
    "csp_toolkit": ("csp.methods.csp_toolkit", "CodeAsSymbolicPlannerWithToolkit"),
    "code_answer_toolkit": ("csp.methods.code_answer_toolkit", "CodeAnswerWithToolkit"),
    "code_interpreter": ("csp.methods.code_interpreter", "CodeInterpreter"),
    "saycan": ("csp.methods.saycan", "SayCan"),
    "hmas2": ("csp.methods.hmas2", "HMAS2"),
}

# Config keys that describe the run rather than the method's constructor.
_NOT_PARAMS = {"name", "kind", "program", "allow_oracle_program"}


class UnknownMethod(KeyError):
    def __str__(self) -> str:
        return str(self.args[0])


def method_class(kind: str) -> type[dspy.Module]:
    if kind not in METHODS:
        raise UnknownMethod(f"unknown method kind {kind!r}; known: {', '.join(METHODS)}")
    module, cls = METHODS[kind]
    return getattr(importlib.import_module(module), cls)


def build_method(config: dict[str, Any], task: Task) -> dspy.Module:
    """Instantiate the method a `conf/method` config names, rejecting parameters it does not take."""
    kind = config.get("kind") or config["name"]
    cls = method_class(kind)
    params = {k: v for k, v in config.items() if k not in _NOT_PARAMS}
    accepted = inspect.signature(cls.__init__).parameters
    unknown = sorted(set(params) - set(accepted))
    if unknown:
        raise ValueError(f"method {config['name']!r} does not take {', '.join(unknown)}")
    program = cls(task, **params)
    if config.get("program"):
        from csp.provenance import load_program

        load_program(program, config["program"])  # a file that is not a program of this method: ProgramError
    return program
