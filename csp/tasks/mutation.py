"""Canonical mutations: a family's own ways of breaking one rule of a valid answer, and where to find them.

A family offers them in a module `mutations` of its package with a function
`canonical_mutations(instance, plan) -> list[Mutation]` (the drawing module is found the same way), so
the contract test over every registered task checks a new family's rules without a list kept elsewhere.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from csp.tasks.base import Instance, Plan, Task


class Mutation(BaseModel):
    """A valid answer changed to break exactly one rule, with the verdict strict scoring must give it."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    what: str = Field(description="how the answer was changed, for people reading a failure")
    answer: str = Field(description="the mutated answer text")
    code: str = Field(description="the rule code strict validation must report")
    step: int | None = Field(default=None, description="the step the verdict must name, when the mutation knows it")
    robot: str | None = Field(default=None, description="the robot the verdict must name, when the mutation knows it")
    time: float | None = Field(default=None, description="the time (s) the verdict must name, when the mutation knows it")


MutationHook = Callable[[Any, Any], list[Mutation]]


def mutation_hook(task: Task[Any, Any]) -> MutationHook | None:
    """The family's `canonical_mutations`, or None when its package offers none."""
    package = type(task).__module__.rsplit(".", 1)[0]
    try:
        module = importlib.import_module(f"{package}.mutations")
    except ModuleNotFoundError as exc:
        if exc.name != f"{package}.mutations":
            raise
        return None
    hook: MutationHook | None = getattr(module, "canonical_mutations", None)
    return hook


def mutations_of(task: Task[Any, Any], instance: Instance, plan: Plan) -> list[Mutation]:
    """The family's mutations of a valid plan of `instance` (empty when the family offers none)."""
    hook = mutation_hook(task)
    return [] if hook is None else hook(instance, plan)
