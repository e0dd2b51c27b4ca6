"""Shape Formation's data: the table's boxes, bowls and target shapes, the arm, an instance, an answer's
moves, and the spec's limits and tiers (metres, seconds)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, model_validator

from csp.tasks.base import Instance, Plan

XY = tuple[float, float]


class ShapeBox(BaseModel):
    model_config = ConfigDict(extra="forbid")
    color: str
    position: XY


class ShapeBowl(BaseModel):
    model_config = ConfigDict(extra="forbid")
    center: XY
    radius: float = Field(gt=0)


class CircleShape(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["circle"] = "circle"
    color: str
    center: XY
    radius: float = Field(gt=0)


class PolygonShape(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["polygon"] = "polygon"
    color: str
    vertices: list[XY] = Field(min_length=3)


class LineShape(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["line"] = "line"
    color: str
    start: XY
    end: XY


Shape = Annotated[CircleShape | PolygonShape | LineShape, Field(discriminator="type")]


class ShapeArm(BaseModel):
    model_config = ConfigDict(extra="forbid")
    home: XY
    v_max: float = Field(gt=0)
    handle_time: float = Field(ge=0)


class ShapeFormationInstance(Instance):
    """A table with boxes, bowls and target shapes, the arm and the rule numbers (metres, seconds)."""

    table: tuple[float, float, float, float]
    box_size: float = Field(gt=0)
    boxes: dict[str, ShapeBox]
    bowls: dict[str, ShapeBowl]
    shapes: list[Shape]
    arm: ShapeArm
    t_max: float = Field(gt=0)
    phases: int = Field(gt=0, description="phases of each closed outline's grid of points")
    on_shape_tolerance: float = Field(ge=0, description="a place this close to a grid point is read as that point")
    spacing_band: tuple[float, float] = Field(description="the band every gap along an outline, over the even gap, "
                                              "lies in for any valid plan (implied by the grid points; stated so "
                                              "outside checkers reading the task card's fields can use it)")
    _slots: list[list[XY]] | None = PrivateAttr(default=None)  # candidate slots, computed once


class Move(BaseModel):
    model_config = ConfigDict(extra="forbid")
    box: str
    place: XY


class ShapeFormationPlan(Plan):
    """The moves in the order the arm performs them."""

    moves: list[Move]


class ShapeFormationLimits(BaseModel):
    """The numbers shared by every tier (the spec's `limits`)."""

    model_config = ConfigDict(extra="forbid")
    table: tuple[float, float, float, float]
    box_size: float
    home: XY
    v_max: float
    handle_time: float
    on_shape_tolerance: float
    phases: int
    gap: tuple[float, float]  # range of the even gap between neighbouring points
    bowl_radius: tuple[float, float]
    shape_clearance: float  # least distance between two filled shapes


class ShapeFormationTier(BaseModel):
    """One tier of the spec: the shapes, boxes per shape, bowls and the time limit (fixed or a factor)."""

    model_config = ConfigDict(extra="forbid")
    shapes: list[Literal["circle", "triangle", "square", "line"]]
    boxes: list[int]
    bowls: int
    t_max: float | None = None  # a fixed time limit, or
    t_factor: float | None = None  # the limit as this factor of the reference's time (rounded up to 0.1 s)

    @model_validator(mode="after")
    def _one_time_limit(self) -> ShapeFormationTier:
        if (self.t_max is None) == (self.t_factor is None):
            raise ValueError("needs exactly one of t_max and t_factor")
        return self

