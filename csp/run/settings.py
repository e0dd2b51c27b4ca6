"""The resolved run configuration, validated with pydantic after Hydra composes it."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from csp.lm import ModelConfig
from csp.sandbox.models import SandboxSettings


class TaskConfig(BaseModel):
    """A `conf/task` entry: the task's name and the options it takes (e.g. `trial` for a closed-loop task)."""

    model_config = ConfigDict(extra="allow")

    name: str


class MethodConfig(BaseModel):
    """A `conf/method` entry: its name, the implementation kind and constructor parameters."""

    model_config = ConfigDict(extra="allow")

    name: str
    kind: str | None = None
    program: str | None = None
    allow_oracle_program: bool = Field(default=False, description="load a program compiled with the oracle "
                                       "(or of unrecorded making) into a run of real models")

    def params(self) -> dict[str, Any]:
        return self.model_dump()


class RunnerConfig(BaseModel):
    """How a run is carried out: how much at once, how fast, how expensive, and where."""

    model_config = ConfigDict(extra="forbid")

    concurrency: int = Field(default=8, ge=1, description="instances evaluated at once")
    sandbox_concurrency: int | None = Field(default=None, ge=1, description="this run's sandboxed programs at once; "
                                            "None: the process's bound (the number of cores)")
    max_rpm: float | None = Field(default=None, gt=0, description="LM requests per minute across all workers")
    max_cost_usd: float | None = Field(default=None, ge=0, description="no instance starts once this is spent")
    backend: Literal["thread", "ray"] = "thread"
    ray_address: str | None = Field(default=None, description="a Ray cluster to join; None: a fresh local instance")
    progress: bool = True
    estimate: bool = Field(default=False, description="print the run's bill (calls, tokens, dollars) and stop before "
                           "any model is called")
    estimate_from: str | None = Field(default=None, description="an earlier run folder whose rounds and reply lengths "
                                      "the estimate assumes (implies estimate)")


class RunSettings(BaseModel):
    """Everything `python -m csp` needs, checked before the first instance."""

    model_config = ConfigDict(extra="forbid")

    task: TaskConfig
    model: ModelConfig
    method: MethodConfig
    split: str = "test"
    n: int | None = Field(default=None, ge=1)
    tiers: list[int] | None = None
    ids: list[str] | None = None
    seed: int = 0
    variant: Literal["plain", "mystery"] = Field(default="plain", description="the prompt vocabulary (csp.variants)")
    runner: RunnerConfig = RunnerConfig()
    sandbox: SandboxSettings = SandboxSettings()
    roles: dict[str, ModelConfig] = Field(default_factory=dict, description="resolved per-role models")

    @field_validator("tiers", "ids", mode="before")
    @classmethod
    def _listify(cls, value: Any) -> Any:
        if value is None or isinstance(value, list):
            return value
        if isinstance(value, (int, str)):
            return [value]
        return list(value)
