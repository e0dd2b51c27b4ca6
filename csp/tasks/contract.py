"""The Task contract: the core every family implements and the optional interfaces (Protocols) it may declare."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar, Generic, Protocol, TypeVar, cast, runtime_checkable

from pydantic import BaseModel

from csp.tasks.facts import FactChanges
from csp.tasks.models import (
    Action,
    Instance,
    NoLimits,
    ParseError,
    Plan,
    Planner,
    Reference,
    Scoring,
    TaskSpec,
    TrialRecord,
    Verdict,
)
from csp.tasks.offers import FamilyOffers


class RejectedInstance(Exception):
    """Raised by a generator for a draw that must not become an instance (unsolvable, degenerate)."""


class IllegalAction(Exception):
    """Raised by `StepwiseTask.apply_step` when a step is illegal in the given state."""

    def __init__(self, code: str, message: str):
        super().__init__(message)
        self.code = code
        self.message = message


InstanceT = TypeVar("InstanceT", bound=Instance)
PlanT = TypeVar("PlanT", bound=Plan)
# The protocols only take instances and plans in, so their type variables are contravariant.
InstanceIn = TypeVar("InstanceIn", bound=Instance, contravariant=True)
PlanIn = TypeVar("PlanIn", bound=Plan, contravariant=True)


class Task(ABC, Generic[InstanceT, PlanT]):
    """A benchmark family's core: generate, prompt, parse, validate, solve and format answers.

    What a family offers beyond the core it declares in its class statement: the interfaces its task
    implements by also subclassing `StepwiseTask`, `ReplayableTask`, `ClosedLoopTask`, `MysteryTask`,
    `FactTask` or `ConfigurableTask`, and its optional modules and published facts in `offers` (a `FamilyOffers`).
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


# What a step-wise family tells a ranker of its candidates (the step-wise oracle asks `ranking_hint`).
# Dataclasses, not pydantic models: a hint may hold a function of the family's, and nothing reads one from a file.
@dataclass(frozen=True)
class RankingHint:
    """How a ranker of a family's step-wise candidates should judge them; each kind is a subclass."""


@dataclass(frozen=True)
class FollowReference(RankingHint):
    """The library holds the reference plan's actions: follow its steps, and off them look one step ahead."""


@dataclass(frozen=True)
class ReferenceOrder(RankingHint):
    """The library holds other actions than the reference's, so the reference gives an order and a target:
    `position` is where the reference has an action's object, its place in the reference's order and how far
    the action puts it from the reference's place (None: the reference does not move it)."""

    position: Callable[[Action], tuple[int, float] | None]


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

    def ranking_hint(self, instance: InstanceIn) -> RankingHint:
        """How a ranker of this instance's candidates should judge them; by default, by the reference's steps."""
        return FollowReference()


@runtime_checkable
class ReplayableTask(StepwiseTask[InstanceIn], Protocol[InstanceIn, PlanIn]):
    """A step-wise task that can also cut a parsed plan into its joint steps (to replay a reference)."""

    @abstractmethod
    def plan_steps(self, instance: InstanceIn, plan: PlanIn) -> list[list[Action]]:
        """A parsed plan as the joint steps of the incremental interface."""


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
class FactTask(Protocol[InstanceIn]):
    """A task whose plans read best as facts (PDDL): an instance page lists them, static ones once, then per step."""

    @abstractmethod
    def plan_facts(self, instance: InstanceIn, answer: str | None) -> FactChanges | None:
        """The answer's plan told as facts, or None when the answer holds no plan to tell."""


@runtime_checkable
class ConfigurableTask(Protocol):
    """A task with options of `conf/task` that change its questions (recorded with every result)."""

    @abstractmethod
    def configure(self, **options: Any) -> Task[Any, Any]:
        """A task like this one with `options` applied."""
