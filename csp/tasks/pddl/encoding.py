"""A task family's PDDL encoding, as LLM+P reads it: the domain, an instance's problem, and a plan mapped back to the
task's answer. PDDL families are their own encoding; a native family has one in `csp/tasks/pddl/encodings/<name>.py`
(an `ENCODING` object) where the encoding is faithful: every plan of the PDDL problem is a valid answer at the same
cost, and every valid answer a plan."""

from __future__ import annotations

import importlib
from abc import ABC, abstractmethod
from typing import Any

from csp.tasks.base import Instance, Task
from csp.tasks.pddl.answer import plan_text
from csp.tasks.pddl.models import GroundAction


class EncodingError(ValueError):
    """A plan that does not map back to the task's answer (an action the encoding does not have)."""


class PddlEncoding(ABC):
    """A faithful PDDL encoding of a task family."""

    @abstractmethod
    def domain(self) -> str:
        """The domain text."""

    @abstractmethod
    def problem(self, instance: Any) -> str:
        """The problem text of one instance."""

    @abstractmethod
    def answer(self, instance: Any, plan: list[GroundAction]) -> str:
        """A plan of the domain as the task's answer text, wrapped in <<< >>> (EncodingError if it does not map)."""


class FamilyEncoding(PddlEncoding):
    """A PDDL family: its own domain file and problem texts, a plan's actions one a line."""

    def __init__(self, task: Any):
        self.task = task

    def domain(self) -> str:
        return str(self.task.domain_text)

    def problem(self, instance: Any) -> str:
        return str(instance.problem)

    def answer(self, instance: Instance, plan: list[GroundAction]) -> str:
        return f"<<<\n{plan_text(plan)}\n>>>"


def encoding_of(task: Task[Any, Any]) -> PddlEncoding | None:
    """The task's PDDL encoding, or None when it ships none."""
    from csp.tasks.pddl.family import PddlTask

    base = getattr(task, "task", task)  # a variant's view encodes as its task does
    if isinstance(base, PddlTask):
        return FamilyEncoding(base)
    try:
        module = importlib.import_module(f"csp.tasks.pddl.encodings.{base.name}")
    except ModuleNotFoundError:
        return None
    encoding = getattr(module, "ENCODING", None)
    return encoding if isinstance(encoding, PddlEncoding) else None
