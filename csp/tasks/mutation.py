"""Canonical mutations: a family's own ways of breaking one rule of a valid answer, and how to get them.

A family offers them in its declaration (`offers.mutations`, a loader of its
`canonical_mutations(instance, plan) -> list[Mutation]`), so the contract test over every registered
task checks a new family's rules without a list kept elsewhere.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from csp.tasks.base import Instance, Plan, Task
from csp.tasks.offers import MutationHook


class Mutation(BaseModel):
    """A valid answer changed to break exactly one rule, with the verdict strict scoring must give it."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    what: str = Field(description="how the answer was changed, for people reading a failure")
    answer: str = Field(description="the mutated answer text")
    code: str = Field(description="the rule code strict validation must report")
    step: int | None = Field(default=None, description="the step the verdict must name, when the mutation knows it")
    robot: str | None = Field(default=None, description="the robot the verdict must name, when the mutation knows it")
    time: float | None = Field(default=None, description="the time (s) the verdict must name, when the mutation knows it")


def mutation_hook(task: Task[Any, Any]) -> MutationHook | None:
    """The family's `canonical_mutations`, or None when its declaration offers none."""
    load = task.offers.mutations
    return None if load is None else load()


def mutations_of(task: Task[Any, Any], instance: Instance, plan: Plan) -> list[Mutation]:
    """The family's mutations of a valid plan of `instance` (empty when the family offers none)."""
    hook = mutation_hook(task)
    return [] if hook is None else hook(instance, plan)
