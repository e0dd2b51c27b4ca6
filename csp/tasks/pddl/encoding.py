"""A task family's PDDL encoding, as LLM+P reads it: the domain, an instance's problem, and a plan mapped back to the
task's answer. PDDL families are their own encoding; a native family offers one (`offers.pddl_encoding`) where the
encoding is faithful: every plan of the PDDL problem is a valid answer at the same cost, and every valid answer a plan."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

from csp.tasks.base import Instance, Task
from csp.tasks.offers import PddlEncoding
from csp.tasks.pddl.answer import plan_text
from csp.tasks.pddl.generators.text import problem_text
from csp.tasks.pddl.models import GroundAction


class PlannerEncoding(ABC):
    """A faithful PDDL encoding of a task family, in the texts a planner reads and the actions it returns."""

    @abstractmethod
    def domain(self) -> str:
        """The domain text."""

    @abstractmethod
    def problem(self, instance: Any) -> str:
        """The problem text of one instance."""

    @abstractmethod
    def answer(self, instance: Any, plan: list[GroundAction]) -> str:
        """A plan of the domain as the task's answer text, wrapped in <<< >>> (EncodingError if it does not map)."""

    @abstractmethod
    def steps(self, instance: Any, plan: Any) -> list[GroundAction]:
        """A plan of the task as actions of the domain, legal exactly where the task's steps are."""


class FamilyEncoding(PlannerEncoding):
    """A PDDL family: its own domain file and problem texts, a plan's actions one a line."""

    def __init__(self, task: Any):
        self.task = task

    def domain(self) -> str:
        return str(self.task.domain_text)

    def problem(self, instance: Any) -> str:
        return str(instance.problem)

    def answer(self, instance: Instance, plan: list[GroundAction]) -> str:
        return f"<<<\n{plan_text(plan)}\n>>>"

    def steps(self, instance: Instance, plan: Any) -> list[GroundAction]:
        return list(plan.steps)


class NativeEncoding(PlannerEncoding):
    """A native family's offered encoding, its problems written as PDDL text and its actions as ground actions."""

    def __init__(self, offered: PddlEncoding):
        self.offered = offered

    def domain(self) -> str:
        return self.offered.domain()

    def problem(self, instance: Any) -> str:
        parts = self.offered.problem(instance)
        return problem_text(parts.name, parts.domain, parts.objects, parts.init, parts.goal)

    def answer(self, instance: Any, plan: list[GroundAction]) -> str:
        return self.offered.answer(instance, [(a.name, *a.args) for a in plan])

    def steps(self, instance: Any, plan: Any) -> list[GroundAction]:
        return [GroundAction(name=name, args=tuple(args)) for name, *args in self.offered.steps(instance, plan)]


def encoding_of(task: Task[Any, Any]) -> PlannerEncoding | None:
    """The task's PDDL encoding, or None when it offers none."""
    from csp.tasks.pddl.family import PddlTask

    base = getattr(task, "task", task)  # a variant's view encodes as its task does
    if isinstance(base, PddlTask):
        return FamilyEncoding(base)
    load = base.offers.pddl_encoding
    return NativeEncoding(load()) if load is not None else None
