"""BoxLift's data: a tier of the spec, an instance's boxes and lifters, an answer's steps of assignments."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from csp.tasks.base import Instance, Plan


class BoxLiftTier(BaseModel):
    """One BoxLift tier: counts and the inclusive ranges weights and capacities are drawn from."""

    model_config = ConfigDict(extra="forbid")

    boxes: int = Field(gt=0)
    lifters: int = Field(gt=0)
    weight: tuple[int, int]
    capacity: tuple[int, int]


class BoxLiftInstance(Instance):
    """Box weights, lifter capacities and the published greedy step budget."""

    boxes: list[int]
    lifters: list[int]
    step_budget: int


class Assignment(BaseModel):
    """One box lifted by a group of lifters."""

    model_config = ConfigDict(extra="forbid")

    weight: int
    lifters: list[int]


class LiftStep(BaseModel):
    """One step's assignments, or the raw text and reason when the step could not be read."""

    model_config = ConfigDict(extra="forbid")

    assignments: list[Assignment] | None = None
    raw: str = ""
    error: str | None = None


class BoxLiftPlan(Plan):
    """The answer's steps, in order."""

    steps: list[LiftStep]
