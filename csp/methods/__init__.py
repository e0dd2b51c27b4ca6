"""Methods: CSP and the baselines, each a dspy.Module registered by kind and built from its config."""

from __future__ import annotations

import inspect
from typing import TYPE_CHECKING, Any

from csp.conf import RUN_KEYS
from csp.methods.base import role_of
from csp.methods.registry import UnknownMethod, method_class, method_names, register_method
from csp.methods.result import MethodResult, Transcript
from csp.tasks.base import Task

if TYPE_CHECKING:  # importing csp.methods (e.g. for MethodResult) does not load DSPy
    import dspy

__all__ = ["MethodResult", "Transcript", "UnknownMethod", "build_method", "method_class", "method_names",
           "register_method", "role_of"]

def build_method(config: dict[str, Any], task: Task) -> dspy.Module:
    """Instantiate the method a `conf/method` config names, rejecting parameters it does not take."""
    kind = config.get("kind") or config["name"]
    cls = method_class(kind)
    from csp.methods.planning import MethodDoesNotApply, method_refusal

    reason = method_refusal(config, task.name)  # a method that needs what not every task has says so first
    if reason:
        raise MethodDoesNotApply(reason)
    params = {k: v for k, v in config.items() if k not in RUN_KEYS}
    accepted = inspect.signature(cls.__init__).parameters
    unknown = sorted(set(params) - set(accepted))
    if unknown:
        raise ValueError(f"method {config['name']!r} does not take {', '.join(unknown)}")
    program = cls(task, **params)
    if config.get("program"):
        from csp.provenance import load_program

        load_program(program, config["program"])  # a file that is not a program of this method: ProgramError
    return program
