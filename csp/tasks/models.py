"""The data models of the Task contract: verdicts, references, instances, plans, task specs, actions and trials."""

from __future__ import annotations

from collections.abc import Callable
from enum import StrEnum
from typing import Any, TypeVar

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    SerializeAsAny,
    ValidationError,
    ValidationInfo,
    model_validator,
)


class Scoring(StrEnum):
    """How strictly a plan is judged.

    `strict` fails a plan at its first illegal action. `paper` reproduces the leniencies of the
    published checkers (per task, documented in the task module) so numbers compare with the
    paper's tables.
    """

    STRICT = "strict"
    PAPER = "paper"


class Verdict(BaseModel):
    """The judgement of one answer: valid or the first violated rule, with metrics."""

    model_config = ConfigDict(extra="forbid")

    valid: bool
    code: str = Field(description="machine-readable rule name, 'ok' when valid")
    message: str = ""
    step: int | None = Field(default=None, description="0-based step of the violation, if any")
    # Where the violation happened, as fields, so drawings and reports never read it back out of the message.
    # Both default to None: verdicts recorded before they existed still load.
    robot: str | None = Field(default=None, description="the robot (agent, arm) that breaks the rule, if one does")
    time: float | None = Field(default=None, description="seconds into the plan of the violation (motion tasks)")
    metrics: dict[str, float] = Field(default_factory=dict)

    @classmethod
    def ok(cls, message: str = "valid plan", **metrics: float) -> Verdict:
        """A valid verdict with its metrics (a valid plan carries metrics['cost'])."""
        return cls(valid=True, code="ok", message=message, metrics=metrics)

    @classmethod
    def fail(cls, code: str, message: str, step: int | None = None, robot: str | None = None,
             time: float | None = None, **metrics: float) -> Verdict:
        """An invalid verdict: the rule broken, a message for people, and where it was broken."""
        return cls(valid=False, code=code, message=message, step=step, robot=robot, time=time, metrics=metrics)


class Reference(BaseModel):
    """A stored reference solution: the plan, its cost, a lower bound and how it was proved."""

    model_config = ConfigDict(extra="forbid")

    answer: str = Field(description="the plan as answer text the validator accepts")
    cost: float
    lower_bound: float
    bound_method: str = Field(description="how the lower bound was obtained")
    proven: bool = Field(description="true when cost == lower_bound (the plan is optimal)")
    solver: str
    seconds: float = Field(description="wall seconds the solver took")


class Instance(BaseModel):
    """Fields every instance has; task modules subclass it with their own fields."""

    model_config = ConfigDict(extra="forbid")

    task: str
    id: str
    tier: int
    seed: int
    reference: Reference | None = None

    def origin(self) -> str | None:
        """The file the instance was imported from, if it was imported (PDDL families keep it)."""
        return None

    def names(self) -> tuple[str, ...]:
        """What a user may call the instance by: its id (imported families add their source file's name)."""
        return (self.id,)

    def content_key(self) -> str:
        """A canonical text of the problem alone (no id, seed, source or reference), for distinctness."""
        data = self.model_dump(mode="json", exclude={"id", "seed", "tier", "reference", "source"})
        return repr(sorted(data.items()))


class Plan(BaseModel):
    """A parsed answer; task modules subclass it."""

    model_config = ConfigDict(extra="forbid")


class ParseError(BaseModel):
    """A parse failure, returned (never raised) so malformed text becomes a verdict."""

    code: str = "malformed"
    message: str


class SplitSpec(BaseModel):
    """A split of the instance set (test is frozen on disk; train/dev come from their own seeds)."""

    model_config = ConfigDict(extra="forbid")

    seed: int
    per_tier: int


class NoLimits(BaseModel):
    """The limits of a family whose spec sets none."""

    model_config = ConfigDict(extra="forbid")


ParamsT = TypeVar("ParamsT", bound=BaseModel)


class ParameterModels(BaseModel):
    """The models a task types its spec's tiers and limits with: the validation context of a `TaskSpec`."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    task: str
    tier: type[BaseModel]
    limits: type[BaseModel]


class TaskSpec(BaseModel):
    """The task spec YAML `tasks/<task>.yaml`: tiers, counts, seeds and limits.

    Tiers and limits are validated into the task's own `tier_model` and `limits_model` as the spec
    loads, so a misspelt or missing parameter stops at load with the task, tier and field named. The
    registry knows the task, so it validates a spec (`csp.tasks.registry.validate_spec`) and hands
    the models over as the validation context.
    """

    model_config = ConfigDict(extra="forbid")

    task: str
    version: int = Field(ge=1, description="benchmark version: bumped whenever the instances or rules change, so "
                         "results of different versions are never mixed")
    description: str = ""
    per_tier: int = Field(gt=0)
    seed: int
    # SerializeAsAny: dumped as the family's models, not as the empty BaseModel the field names.
    tiers: list[SerializeAsAny[BaseModel]] = Field(min_length=1)
    limits: SerializeAsAny[BaseModel] = Field(default_factory=NoLimits)
    splits: dict[str, SplitSpec] = Field(default_factory=dict)
    max_attempts_per_instance: int = 1000

    @model_validator(mode="before")
    @classmethod
    def _typed_parameters(cls, data: Any, info: ValidationInfo) -> Any:
        """Validate the raw tiers and limits into the models the task declares (given as the context)."""
        if not isinstance(data, dict) or not isinstance(data.get("task"), str):
            return data  # the field validation reports the missing or malformed task name
        models = info.context
        if not isinstance(models, ParameterModels):
            # Untyped tiers would validate into empty models and lose every parameter, so refuse.
            raise ValueError("a task spec is validated with its task's parameter models "
                             "(csp.tasks.registry.validate_spec)")
        typed = dict(data)
        typed["tiers"] = [_params(models.tier, raw, f"task {models.task} tier {number}")
                          for number, raw in enumerate(data.get("tiers") or [], start=1)]
        typed["limits"] = _params(models.limits, data.get("limits") or {}, f"task {models.task} limits")
        return typed

    def tier_params(self, tier: int, model: type[ParamsT]) -> ParamsT:
        """The parameters of `tier` (1-based) as the task's tier model."""
        return _narrow(self.tiers[tier - 1], model)

    def limits_as(self, model: type[ParamsT]) -> ParamsT:
        """The spec's limits as the task's limits model."""
        return _narrow(self.limits, model)

    def split(self, name: str) -> SplitSpec:
        """Seed and count of a split; `test` is the frozen default split."""
        if name == "test":
            return SplitSpec(seed=self.seed, per_tier=self.per_tier)
        if name not in self.splits:
            raise KeyError(f"task {self.task!r} has no split {name!r}; known: test, {', '.join(self.splits)}")
        return self.splits[name]


def _params(model: type[BaseModel], raw: Any, where: str) -> BaseModel:
    """`raw` validated into `model`; a failure names where it is and the first field at fault."""
    if isinstance(raw, model):
        return raw
    try:
        return model.model_validate(raw)
    except ValidationError as exc:
        first = exc.errors()[0]
        field = ".".join(map(str, first["loc"]))
        message = str(first["ctx"]["error"]) if "error" in first.get("ctx", {}) else first["msg"]
        raise ValueError(f"{where}: {f'{field}: ' if field else ''}{message}") from None


def _narrow(params: BaseModel, model: type[ParamsT]) -> ParamsT:
    """`params` as `model`, which the spec validated it into (TypeError if asked for another model)."""
    if not isinstance(params, model):
        raise TypeError(f"spec parameters are {type(params).__name__}, not {model.__name__}")
    return params


class Action(BaseModel):
    """One robot's action in the incremental interface (SayCan, HMAS-2)."""

    model_config = ConfigDict(frozen=True)

    text: str = Field(description="the action as it appears in the task's answer format")
    robot: str = Field(default="robot", description="the robot that acts")
    data: Any = Field(default=None, description="task-specific structured form of the action")



class PlanRequest(BaseModel):
    """What a closed loop asks its planner: the scene as perceived now (with no reference plan) and its prompt.

    The loop hands the scene over instead of publishing it itself: the caller decides who may know it
    (the runner marks it as the instance under evaluation, so the oracle plans from where things are)."""

    scene: SerializeAsAny[Instance]
    prompt: str


Planner = Callable[[PlanRequest], str]  # a closed-loop planner: the scene and its prompt in, answer text out


class TrialRecord(BaseModel):
    """What every closed-loop trial reports; a family's trial record subclasses it with its own fields."""

    success: bool = Field(description="whether the trial reached the goal in the simulator")
    reason: str = Field(description="why the trial ended, for people")
