"""The Task contract (core, step-wise and closed-loop interfaces), its data models and the task registry."""

from __future__ import annotations

import importlib
import pkgutil
from abc import ABC, abstractmethod
from collections.abc import Callable
from enum import StrEnum
from typing import Any, ClassVar, Generic, Protocol, TypeVar, cast, runtime_checkable

from pydantic import BaseModel, ConfigDict, Field, SerializeAsAny, ValidationError, model_validator

from csp.tasks.facts import FactChanges
from csp.tasks.offers import FamilyOffers
from csp.tasks.offers import PaperReading as PaperReading  # re-exported: families declare them from here
from csp.tasks.offers import PublishedFigures as PublishedFigures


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


class TaskSpec(BaseModel):
    """The task spec YAML `tasks/<task>.yaml`: tiers, counts, seeds and limits.

    Tiers and limits are validated into the task's own `tier_model` and `limits_model` as the spec
    loads, so a misspelt or missing parameter stops at load with the task, tier and field named.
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
    def _typed_parameters(cls, data: Any) -> Any:
        """Validate the raw tiers and limits into the models the task declares."""
        if not isinstance(data, dict) or not isinstance(data.get("task"), str):
            return data  # the field validation reports the missing or malformed task name
        task = get_task(data["task"])
        typed = dict(data)
        typed["tiers"] = [_params(task.tier_model, raw, f"task {task.name} tier {number}")
                          for number, raw in enumerate(data.get("tiers") or [], start=1)]
        typed["limits"] = _params(task.limits_model, data.get("limits") or {}, f"task {task.name} limits")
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


class RejectedInstance(Exception):
    """Raised by a generator for a draw that must not become an instance (unsolvable, degenerate)."""


class IllegalAction(Exception):
    """Raised by `StepwiseTask.apply_step` when a step is illegal in the given state."""

    def __init__(self, code: str, message: str):
        super().__init__(message)
        self.code = code
        self.message = message


class Action(BaseModel):
    """One robot's action in the incremental interface (SayCan, HMAS-2)."""

    model_config = ConfigDict(frozen=True)

    text: str = Field(description="the action as it appears in the task's answer format")
    robot: str = Field(default="robot", description="the robot that acts")
    data: Any = Field(default=None, description="task-specific structured form of the action")


InstanceT = TypeVar("InstanceT", bound=Instance)
PlanT = TypeVar("PlanT", bound=Plan)
# The protocols only take instances and plans in, so their type variables are contravariant.
InstanceIn = TypeVar("InstanceIn", bound=Instance, contravariant=True)
PlanIn = TypeVar("PlanIn", bound=Plan, contravariant=True)


class Task(ABC, Generic[InstanceT, PlanT]):
    """A benchmark family's core: generate, prompt, parse, validate, solve and format answers.

    What a family offers beyond the core it declares in its class statement: the interfaces its task
    implements by also subclassing `StepwiseTask`, `ReplayableTask`, `ClosedLoopTask`, `MysteryTask` or
    `ConfigurableTask`, and its optional modules and published facts in `offers` (a `FamilyOffers`).
    `offered(task)` reads both.
    """

    name: ClassVar[str]
    title: ClassVar[str]  # the family's name in reports and tables
    instance_model: ClassVar[type[Instance]]
    plan_model: ClassVar[type[Plan]]
    tier_model: ClassVar[type[BaseModel]]
    limits_model: ClassVar[type[BaseModel]] = NoLimits
    multi_robot: ClassVar[bool] = False
    motion: ClassVar[bool] = False  # plans are timed trajectories, drawn as paths in the instance pages
    # The family's optional parts (drawing, mutations, published reader, benchmark, the paper's facts).
    offers: ClassVar[FamilyOffers] = FamilyOffers()

    # -- the core -----------------------------------------------------------------------
    @abstractmethod
    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> InstanceT:
        """Draw one instance of `tier` (1-based) from `seed`; raise RejectedInstance to skip it.
        Generators never solve: references are added when the instances are frozen."""

    def symmetry_key(self, instance: InstanceT) -> str:
        """The problem up to renaming of its colours, agents or blocks: the generator rejects an
        instance whose key equals an earlier one's. Default: the content key (no renaming symmetry)."""
        return instance.content_key()

    @abstractmethod
    def prompt(self, instance: InstanceT) -> str:
        """The question text given to every method."""

    @abstractmethod
    def parse(self, text: str) -> PlanT | ParseError:
        """Parse answer text into a plan; never raises."""

    @abstractmethod
    def validate(self, instance: InstanceT, plan: PlanT, scoring: Scoring = Scoring.STRICT) -> Verdict:
        """Judge a parsed plan; never raises. A valid verdict carries metrics['cost']."""

    @abstractmethod
    def solve(self, instance: InstanceT, budget_s: float | None = None) -> Reference:
        """The reference solver: optimal with proof where tractable, else best-known with a bound."""

    @abstractmethod
    def format_answer(self, instance: InstanceT, plan: PlanT) -> str:
        """Render a plan in the task's answer format (text `parse` reads back)."""

    # -- shared behaviour ------------------------------------------------------------------
    def check_paper(self, instance: InstanceT, text: str) -> Verdict:
        """`paper` scoring of answer text; tasks whose published checker reads the raw text override it."""
        plan = self.parse(text)
        if isinstance(plan, ParseError):
            return Verdict.fail(plan.code, plan.message)
        return self.validate(instance, plan, Scoring.PAPER)

    def check(self, instance: InstanceT, text: str, scoring: Scoring = Scoring.STRICT) -> Verdict:
        """Parse and validate answer text, adding the reference cost (and, under strict, the cost ratio)."""
        try:
            text = text if isinstance(text, str) else str(text)
            if Scoring(scoring) is Scoring.PAPER:
                verdict = self.check_paper(instance, text)
            else:
                plan = self.parse(text)
                if isinstance(plan, ParseError):
                    return Verdict.fail(plan.code, plan.message)
                verdict = self.validate(instance, plan, Scoring.STRICT)
        except Exception as exc:  # a validator bug must not crash an evaluation; report it loudly
            return Verdict.fail("validator_error", f"{type(exc).__name__}: {exc}")
        ref = instance.reference
        if verdict.valid and ref is not None and "cost" in verdict.metrics:
            verdict.metrics["reference_cost"] = ref.cost
            # The reference is optimal under the strict rules, so the ratio is a strict metric: a
            # released checker may accept a cheaper plan that breaks one (BoxNet's live-state pushes
            # let a box move twice in a step), and a ratio below 1 there would misstate optimality.
            if ref.cost > 0 and Scoring(scoring) is Scoring.STRICT:
                verdict.metrics["ratio"] = verdict.metrics["cost"] / ref.cost
        return verdict

    def load_instance(self, data: dict[str, Any]) -> InstanceT:
        """An instance of this task from its stored (YAML) fields."""
        return cast(InstanceT, self.instance_model.model_validate(data))

    def plan_facts(self, instance: InstanceT, answer: str | None) -> FactChanges | None:
        """The answer's plan told as facts for an instance page, or None: a family of facts (PDDL) offers them."""
        return None


# The optional interfaces are runtime-checkable Protocols that families also subclass explicitly: the
# subclassing makes a family say what it offers (and a missing method fails at instantiation, since
# the methods are abstract), while the structural isinstance check also answers for wrappers that
# forward attributes to their task (the variants' view), which an ABC registration could not.


@runtime_checkable
class StepwiseTask(Protocol[InstanceIn]):
    """The incremental interface step-wise methods (SayCan, HMAS-2) plan through, one joint step at a time."""

    step_limit: ClassVar[int]  # joint steps per episode unless the method's config overrides it

    @abstractmethod
    def initial_state(self, instance: InstanceIn) -> Any:
        """The state before any step."""

    @abstractmethod
    def legal_actions(self, instance: InstanceIn, state: Any) -> list[Action]:
        """Every single-robot action legal in `state`."""

    @abstractmethod
    def apply_step(self, instance: InstanceIn, state: Any, actions: list[Action]) -> Any:
        """The state after one joint step; raises IllegalAction if the step is illegal."""

    @abstractmethod
    def is_goal(self, instance: InstanceIn, state: Any) -> bool:
        """Whether `state` meets the instance's goal."""

    @abstractmethod
    def distance_to_goal(self, instance: InstanceIn, state: Any) -> float:
        """A cheap estimate of remaining cost (lower is closer), used to judge progress."""

    @abstractmethod
    def assemble(self, instance: InstanceIn, steps: list[list[Action]]) -> str:
        """Answer text for a plan built step by step from chosen actions."""

    def describe_state(self, instance: InstanceIn, state: Any) -> str:
        """A short text of the current state for step-wise prompts."""
        return repr(state)


@runtime_checkable
class ReplayableTask(StepwiseTask[InstanceIn], Protocol[InstanceIn, PlanIn]):
    """A step-wise task that can also cut a parsed plan into its joint steps (to replay a reference)."""

    @abstractmethod
    def plan_steps(self, instance: InstanceIn, plan: PlanIn) -> list[list[Action]]:
        """A parsed plan as the joint steps of the incremental interface."""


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


@runtime_checkable
class ClosedLoopTask(Protocol[InstanceIn]):
    """A task judged by trials: its simulator runs the plan, perceives the scene and asks the planner
    again after every surprise, so the verdict is the trial's, not a check of one answer text."""

    trial_options_model: ClassVar[type[BaseModel]]  # the run config's `task.trial` options, typed

    @abstractmethod
    def run_trial(self, instance: InstanceIn, planner: Planner, options: BaseModel) -> TrialRecord:
        """Run one trial of `instance`, asking `planner` for a plan each time the scene changes."""

    @abstractmethod
    def trial_verdict(self, instance: InstanceIn, trial: TrialRecord) -> Verdict:
        """The verdict of a finished trial (valid verdicts carry metrics['cost'])."""


@runtime_checkable
class MysteryTask(Protocol[InstanceIn]):
    """A task the mystery variant can rename: it names the words of an instance's question to disguise."""

    @abstractmethod
    def mystery_vocabulary(self, instance: InstanceIn) -> list[str]:
        """The task's own words in `instance` (objects, actions, predicates) that the variant renames."""


@runtime_checkable
class ConfigurableTask(Protocol):
    """A task with options of `conf/task` that change its questions (recorded with every result)."""

    @abstractmethod
    def configure(self, **options: Any) -> Task[Any, Any]:
        """A task like this one with `options` applied."""


# -- registry ------------------------------------------------------------------------------
TaskClassT = TypeVar("TaskClassT", bound=type[Task[Any, Any]])
_REGISTRY: dict[str, type[Task[Any, Any]]] = {}
_INSTANCES: dict[str, Task[Any, Any]] = {}  # one task object per name, so caches kept on a task live on
_DISCOVERED = False


def register(cls: TaskClassT) -> TaskClassT:
    """Class decorator: make a task available by its `name`."""
    _REGISTRY[cls.name] = cls
    return cls


# Spec-driven families (e.g. csp.tasks.pddl): one class serves many tasks found in `tasks/`, so a
# family registers how to list its task names and how to build a task by name (None if not its own).
_FAMILIES: list[tuple[Callable[[], list[str]], Callable[[str], Task[Any, Any] | None]]] = []


def register_family(names: Callable[[], list[str]], make: Callable[[str], Task[Any, Any] | None]) -> None:
    """Make every task of a spec-driven family available: `names()` lists them, `make(name)` builds one."""
    _FAMILIES.append((names, make))


def _from_family(name: str) -> Task[Any, Any] | None:
    """The task a spec-driven family builds for `name`, if one does."""
    for _names, make in _FAMILIES:
        task = make(name)
        if task is not None:
            return task
    return None


def _discover() -> None:
    # Importing every module of the package registers its tasks, so adding a task touches one module.
    global _DISCOVERED
    if _DISCOVERED:
        return
    import csp.tasks as package

    for info in pkgutil.iter_modules(package.__path__):
        if info.ispkg:  # a family is a package; the modules beside them (base, store, parsing) are shared
            importlib.import_module(f"csp.tasks.{info.name}")
    _DISCOVERED = True


def task_names() -> list[str]:
    """The built-in tasks (each a package of csp.tasks); `all_task_names` adds the spec-driven families."""
    _discover()
    return sorted(_REGISTRY)


def all_task_names() -> list[str]:
    """Every task `get_task` knows: the built-in ones and those of spec-driven families (e.g. PDDL)."""
    _discover()
    return sorted(set(_REGISTRY).union(*(names() for names, _make in _FAMILIES)))


class UnknownTask(KeyError):
    """`get_task` was asked for a name no family registers; the message lists the known ones."""

    def __str__(self) -> str:
        return str(self.args[0])


def get_task(name: str) -> Task[Any, Any]:
    """The task registered under `name`: one object per name per process."""
    task = _INSTANCES.get(name)
    if task is None:
        task = _INSTANCES[name] = _build(name)
    return task


def _build(name: str) -> Task[Any, Any]:
    """A new task object for `name`: its own package's class, else any registered family's."""
    if name not in _REGISTRY and name.isidentifier():
        # Most tasks live in a package of their own name: importing just it keeps start-up cheap
        # (sandboxed oracle programs call this), falling back to importing every task package.
        try:
            importlib.import_module(f"csp.tasks.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"csp.tasks.{name}":
                raise
    if name not in _REGISTRY:
        _discover()
    if name not in _REGISTRY:
        task = _from_family(name)
        if task is not None:
            return task
        raise UnknownTask(f"unknown task {name!r}; known tasks: {', '.join(all_task_names())}")
    return _REGISTRY[name]()


# What `offered` names for each interface a task class implements, in the order it lists them.
_INTERFACES: tuple[tuple[str, type], ...] = (
    ("stepwise", StepwiseTask), ("replay", ReplayableTask), ("closed_loop", ClosedLoopTask),
    ("mystery", MysteryTask), ("configure", ConfigurableTask))


def offered(task: Task[Any, Any]) -> list[str]:
    """Everything `task` offers beyond the core: the interfaces its class implements, then its filled `offers` slots."""
    return [name for name, protocol in _INTERFACES if isinstance(task, protocol)] + task.offers.slots()
