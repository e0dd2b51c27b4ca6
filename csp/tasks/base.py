"""The Task contract every benchmark family implements, its data models and the task registry."""

from __future__ import annotations

import importlib
import pkgutil
from abc import ABC, abstractmethod
from collections.abc import Callable
from enum import StrEnum
from typing import Any, ClassVar, Generic, TypeVar

from pydantic import BaseModel, ConfigDict, Field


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

    def content_key(self) -> str:
        """A canonical text of the problem alone (no id, seed or reference), for distinctness."""
        data = self.model_dump(mode="json", exclude={"id", "seed", "tier", "reference"})
        return repr(sorted(data.items()))


class Plan(BaseModel):
    """A parsed answer; task modules subclass it."""

    model_config = ConfigDict(extra="forbid")


class ParseError(BaseModel):
    """A parse failure, returned (never raised) so malformed text becomes a verdict."""

    code: str = "malformed"
    message: str


class TierParams(BaseModel):
    """One tier of a task spec: free-form parameters the task module validates itself."""

    model_config = ConfigDict(extra="allow")


class SplitSpec(BaseModel):
    """A split of the instance set (test is frozen on disk; train/dev come from their own seeds)."""

    model_config = ConfigDict(extra="forbid")

    seed: int
    per_tier: int


class TaskSpec(BaseModel):
    """The task spec YAML `tasks/<task>.yaml`: tiers, counts, seeds and limits."""

    model_config = ConfigDict(extra="forbid")

    task: str
    version: int = Field(ge=1, description="benchmark version: bumped whenever the instances or rules change, so "
                         "results of different versions are never mixed")
    description: str = ""
    per_tier: int = Field(gt=0)
    seed: int
    tiers: list[dict[str, Any]] = Field(min_length=1)
    limits: dict[str, Any] = Field(default_factory=dict)
    splits: dict[str, SplitSpec] = Field(default_factory=dict)
    max_attempts_per_instance: int = 1000

    def split(self, name: str) -> SplitSpec:
        """Seed and count of a split; `test` is the frozen default split."""
        if name == "test":
            return SplitSpec(seed=self.seed, per_tier=self.per_tier)
        if name not in self.splits:
            raise KeyError(f"task {self.task!r} has no split {name!r}; known: test, {', '.join(self.splits)}")
        return self.splits[name]


class RejectedInstance(Exception):
    """Raised by a generator for a draw that must not become an instance (unsolvable, degenerate)."""


class IllegalAction(Exception):
    """Raised by `Task.apply_step` when a step is illegal in the given state."""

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


class Task(ABC, Generic[InstanceT, PlanT]):
    """A benchmark family: six questions (models, generate, prompt, parse, validate, solve)."""

    name: ClassVar[str]
    instance_model: ClassVar[type[Instance]]
    plan_model: ClassVar[type[Plan]]
    multi_robot: ClassVar[bool] = False

    # -- the six questions -------------------------------------------------------------
    @abstractmethod
    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> InstanceT:
        """Draw one instance of `tier` (1-based) from `seed`; raise RejectedInstance to skip it."""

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

    # -- incremental interface for step-wise methods (SayCan, HMAS-2) ------------------------
    def initial_state(self, instance: InstanceT) -> Any:
        raise NotImplementedError(f"{self.name} has no incremental interface")

    def legal_actions(self, instance: InstanceT, state: Any) -> list[Action]:
        """Every single-robot action legal in `state`."""
        raise NotImplementedError(f"{self.name} has no incremental interface")

    def apply_step(self, instance: InstanceT, state: Any, actions: list[Action]) -> Any:
        """The state after one joint step; raises IllegalAction if the step is illegal."""
        raise NotImplementedError(f"{self.name} has no incremental interface")

    def is_goal(self, instance: InstanceT, state: Any) -> bool:
        raise NotImplementedError(f"{self.name} has no incremental interface")

    def distance_to_goal(self, instance: InstanceT, state: Any) -> float:
        """A cheap estimate of remaining cost (lower is closer), used to judge progress."""
        raise NotImplementedError(f"{self.name} has no incremental interface")

    def assemble(self, instance: InstanceT, steps: list[list[Action]]) -> str:
        """Answer text for a plan built step by step from chosen actions."""
        raise NotImplementedError(f"{self.name} has no incremental interface")

    def describe_state(self, instance: InstanceT, state: Any) -> str:
        """A short text of the current state for step-wise prompts."""
        return repr(state)

    def plan_steps(self, instance: InstanceT, plan: PlanT) -> list[list[Action]]:
        """A parsed plan as the joint steps of the incremental interface (to replay a reference)."""
        raise NotImplementedError(f"{self.name} cannot replay a plan step by step")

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
        return self.instance_model.model_validate(data)  # type: ignore[return-value]


# -- registry ------------------------------------------------------------------------------
_REGISTRY: dict[str, type[Task]] = {}
_DISCOVERED = False


def register(cls: type[Task]) -> type[Task]:
    """Class decorator: make a task available by its `name`."""
    _REGISTRY[cls.name] = cls
    return cls


# Spec-driven families (e.g. csp.tasks.pddl): one class serves many tasks found in `tasks/`, so a
# family registers how to list its task names and how to build a task by name (None if not its own).
_FAMILIES: list[tuple[Callable[[], list[str]], Callable[[str], Task | None]]] = []


def register_family(names: Callable[[], list[str]], make: Callable[[str], Task | None]) -> None:
    """Make every task of a spec-driven family available: `names()` lists them, `make(name)` builds one."""
    _FAMILIES.append((names, make))


def _from_family(name: str) -> Task | None:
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
    """The built-in tasks (each a module of csp.tasks); `all_task_names` adds the spec-driven families."""
    _discover()
    return sorted(_REGISTRY)


def all_task_names() -> list[str]:
    """Every task `get_task` knows: the built-in ones and those of spec-driven families (e.g. PDDL)."""
    _discover()
    return sorted(set(_REGISTRY).union(*(names() for names, _make in _FAMILIES)))


class UnknownTask(KeyError):
    def __str__(self) -> str:
        return str(self.args[0])


def get_task(name: str) -> Task:
    """The task instance registered under `name`."""
    if name not in _REGISTRY and name.isidentifier():
        # Most tasks live in a module of their own name: importing just it keeps start-up cheap
        # (sandboxed oracle programs call this), falling back to importing every task module.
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
