"""What a task family offers beyond the core contract, declared in one place: its task class's `offers`.

The slots that are modules of the family (drawing, canonical mutations, published reader, benchmark,
PDDL encoding) hold zero-argument loaders rather than the modules themselves: those modules import the
family's task module (and a drawing imports matplotlib), so the task module names them without importing
them, and the loader imports on first use. Each slot is typed by the Protocol its module keeps.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal, Protocol, runtime_checkable

from pydantic import BaseModel, ConfigDict, Field

if TYPE_CHECKING:  # the modules below import this one; the types are only read by the checker
    from csp.tasks.base import TaskSpec
    from csp.tasks.mutation import Mutation


@runtime_checkable
class Drawing(Protocol):
    """A family's drawing module: a picture of an instance (and plan) at a time, and an animation's length."""

    def draw(self, ax: Any, instance: Any, plan: Any, verdict: Any, t: float | None) -> None:
        """Draw `instance` (and `plan`, its verdict's violation marked) at `t` seconds, the whole plan when None."""

    def duration(self, instance: Any, plan: Any) -> float:
        """Seconds an animation of the plan takes."""


@runtime_checkable
class PublishedReader(Protocol):
    """A family's reader of the paper's published data set: its folder there and how to read it."""

    FOLDER: str

    # Any, not csp.published.common.Reading: the published layer is built on this one, and naming its
    # type here would make the two packages import each other.
    def read(self, root: Path, spec: TaskSpec) -> Any:
        """The instances of the folder `FOLDER` under `root` (a `csp.published.common.Reading`)."""


@runtime_checkable
class Bench(Protocol):
    """A family's own benchmark, run as `python -m csp.bench <task> [ARGS]`."""

    def main(self, argv: list[str]) -> int:
        """Run the benchmark on its command-line arguments; the exit code."""


MutationHook = Callable[[Any, Any], "list[Mutation]"]  # (instance, valid plan) -> its canonical mutations


PddlAtom = tuple[str, ...]  # a ground fact or action of PDDL: its name, then its objects


class PddlProblem(BaseModel):
    """One instance as a PDDL problem, in its parts (csp.tasks.pddl writes the problem file)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    name: str
    domain: str
    objects: dict[str, list[str]] = Field(description="type -> its objects, types and objects in written order")
    init: list[PddlAtom]
    goal: list[PddlAtom]


class EncodingError(ValueError):
    """A PDDL plan that does not map back to the family's answer (an action the encoding does not have)."""


@runtime_checkable
class PddlEncoding(Protocol):
    """A family's faithful PDDL encoding (LLM+P plans over it): every plan of an instance's problem is a valid
    answer at the same cost, and every valid answer a plan."""

    def domain(self) -> str:
        """The domain text."""

    def problem(self, instance: Any) -> PddlProblem:
        """The problem of one instance."""

    def answer(self, instance: Any, plan: list[PddlAtom]) -> str:
        """A plan of the domain as the family's answer text, wrapped in <<< >>> (EncodingError if it does not map)."""

    def steps(self, instance: Any, plan: Any) -> list[PddlAtom]:
        """A plan of the family as actions of the domain, legal in PDDL exactly where its steps are legal natively
        (read step by step in the family's own state, up to the first illegal step)."""


class PaperReading(BaseModel):
    """A task's released evaluation, as far as it chooses the texts its checker reads
    (csp.published.paper.reading applies it)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    script: str = Field(description="the released evaluation script these facts come from")
    judges_response: bool = Field(description="the raw last response is judged too; either passing solves it")
    token_limit: int = Field(gt=0, description="program stdout + stderr over this many tokens becomes TOO_LONG")
    on_timeout: Literal["empty", "response"] = Field(
        description="the program text when the program was stopped at the time limit")


class PublishedFigures(BaseModel):
    """A family's row of Table I of Code-as-Symbolic-Planner (Chen, Hao, Zhang, Fan; GPT-4o): success
    percent by method, under the paper's own scoring."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    row: int = Field(ge=1, description="the row's place in Table I (1 = first)")
    success_pct: dict[str, float] = Field(description="our method name -> published percent of samples solved")


@dataclass(frozen=True)
class FamilyOffers:
    """The optional parts of a family, each a typed slot (None: not offered).

    What a family offers through methods of its task class (the step-wise, replay, closed-loop,
    mystery-vocabulary and configuration interfaces) it declares by subclassing the contract's
    Protocols in the same class statement; `csp.tasks.registry.offered` reads both. A dataclass, not a
    pydantic model: its slots hold functions, and nothing reads it from a file.
    """

    drawing: Callable[[], Drawing] | None = None  # loads the drawing module
    mutations: Callable[[], MutationHook] | None = None  # loads the canonical mutations, for the contract test
    published: Callable[[], PublishedReader] | None = None  # loads the reader of the paper's published data set
    bench: Callable[[], Bench] | None = None  # loads the family's own benchmark
    pddl_encoding: Callable[[], PddlEncoding] | None = None  # loads the family's faithful PDDL encoding
    paper_reading: PaperReading | None = None  # which texts the paper's released evaluation hands its checker
    published_figures: PublishedFigures | None = None  # the family's row of the paper's Table I

    def slots(self) -> list[str]:
        """The names of the slots this family fills, in declaration order."""
        return [name for name, value in vars(self).items() if value is not None]
