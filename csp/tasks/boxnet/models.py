"""BoxNet's data: the grid, its squares and arms, an instance's boxes and targets, an answer's steps, a tier."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, model_validator

from csp.tasks.base import Instance, Plan

COLOURS = ("blue", "red", "green")

Square = tuple[int, int]


class BoxnetInstance(Instance):
    """A rows x cols grid and, per colour, the centre [x, y] of its box's and its target's square."""

    rows: int = Field(gt=0)
    cols: int = Field(gt=0)
    boxes: dict[str, tuple[float, float]]
    targets: dict[str, tuple[float, float]]

    @model_validator(mode="after")
    def _check(self) -> BoxnetInstance:
        if set(self.boxes) != set(self.targets) or not set(self.boxes) <= set(COLOURS):
            raise ValueError(f"boxes and targets need the same colours among {', '.join(COLOURS)}")
        for centre in [*self.boxes.values(), *self.targets.values()]:
            if square_of(self, centre) is None:
                raise ValueError(f"{list(centre)} is not a square centre of the {self.rows}x{self.cols} grid")
        return self


class BoxnetPlan(Plan):
    """The answer's steps, each the (agent key, action) pairs in written order, duplicates kept."""

    steps: list[list[tuple[str, str]]]


class BoxnetTier(BaseModel):
    """One tier of the spec: the grid's size."""

    model_config = ConfigDict(extra="forbid")

    rows: int = Field(gt=0)
    cols: int = Field(gt=0)


def square_of(instance: BoxnetInstance, centre: tuple[float, float]) -> Square | None:
    """The (row, col) of the square centred at `centre`, or None if no square has that centre."""
    rc = []
    for value, size in zip(centre, (instance.rows, instance.cols), strict=True):
        index = value - 0.5
        if index != int(index) or not 0 <= index < size:
            return None
        rc.append(int(index))
    return rc[0], rc[1]


def centre_text(square: Square) -> str:
    """The square's centre as written in answers: `[0.5, 1.5]`."""
    return f"[{square[0] + 0.5}, {square[1] + 0.5}]"


def agent_name(square: Square) -> str:
    """The arm of a square, named after its centre: `Agent[0.5, 1.5]`."""
    return f"Agent{centre_text(square)}"
