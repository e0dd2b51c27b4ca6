"""BoxNet3D's data: the tiers and limits of the spec, the table's arms, zones, boxes and bowls, an instance,
an answer's pick_place actions, and a closed-loop trial's options."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from csp.tasks.base import Instance, Plan

DONE = "done"  # zone marker of a box inside its own bowl
OFF = "outside"  # zone marker of a box that lies in no zone (off the band, or unseen)


class Boxnet3dTier(BaseModel):
    """One tier of the spec: how many arms and boxes."""

    model_config = ConfigDict(extra="forbid")

    arms: int = Field(ge=2)
    boxes: int = Field(ge=1)


class Boxnet3dLimits(BaseModel):
    """The spec's limits: border capacity for the generator, slip chance and action limit for the bench."""

    model_config = ConfigDict(extra="forbid")

    border_capacity: int = 4
    slip_prob: float = 0.1
    max_steps: int = 60


class TableArm(BaseModel):
    """One arm: base position on the table and the zones it can reach."""

    model_config = ConfigDict(extra="forbid")
    base: list[float]
    reach: list[str]


class ZoneSpec(BaseModel):
    """A workspace region or a border zone: an axis-aligned rectangle [xmin, ymin, xmax, ymax]."""

    model_config = ConfigDict(extra="forbid")
    kind: Literal["region", "border"]
    rect: list[float]


class TableBox(BaseModel):
    """A coloured box lying on the table."""

    model_config = ConfigDict(extra="forbid")
    color: str
    position: list[float] = Field(description="[x, y] of the box centre on the table")


class TableBowl(BaseModel):
    """A bowl on the table that takes the boxes of its colour."""

    model_config = ConfigDict(extra="forbid")
    color: str
    center: list[float]
    radius: float


class Boxnet3dInstance(Instance):
    """A seeded scene: arms in a row, their zones, colour boxes and same-colour bowls."""

    task: str = "boxnet3d"
    arms: dict[str, TableArm]
    zones: dict[str, ZoneSpec]
    boxes: dict[str, TableBox]
    bowls: dict[str, TableBowl]
    box_size: float
    border_capacity: int


class PickPlace(BaseModel):
    model_config = ConfigDict(extra="forbid")
    arm: str
    box: str
    destination: str

    def text(self) -> str:
        return f"pick_place({self.arm}, {self.box}, {self.destination})"


class Boxnet3dPlan(Plan):
    actions: list[PickPlace]



class TrialOptions(BaseModel):
    """A closed-loop trial's settings (the run config's `task.trial`): perception, slips and limits."""

    model_config = ConfigDict(extra="forbid")

    perception: Literal["state", "camera"] = Field(default="state", description="how the scene is observed")
    slip_prob: float = Field(default=0.1, ge=0, le=1, description="chance that an executed action slips")
    max_steps: int = Field(default=60, ge=1, description="executed actions before the trial stops")
    max_plans: int | None = Field(default=None, ge=1, description="planner calls; default max_steps")
    seed: int | None = Field(default=None, description="the slips' random seed; default the instance's")
    forced_slips: tuple[int, ...] = Field(default=(), description="indices of actions that always slip")
    frames_dir: str | None = Field(default=None, description="where to write rendered frames, if anywhere")
    frame_every: int = Field(default=24, ge=1, description="simulation steps between frames")
    gui: bool = False
