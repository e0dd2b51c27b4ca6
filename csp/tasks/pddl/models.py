"""Typed models of a grounded-ready PDDL domain and problem (STRIPS, typing, negative preconditions, equality)."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

Fact = tuple[str, ...]  # a ground atom: predicate name, then its objects


class Literal(BaseModel):
    """A (possibly negated) atom over parameters (`?x`) and constants; `=` is equality."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    predicate: str
    args: tuple[str, ...]
    positive: bool = True

    def text(self) -> str:
        """The literal in PDDL syntax."""
        atom = f"({' '.join((self.predicate, *self.args))})"
        return atom if self.positive else f"(not {atom})"


class Parameter(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str = Field(description="with its leading `?`")
    type: str


class Predicate(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    parameters: tuple[Parameter, ...]


class Schema(BaseModel):
    """An action schema: preconditions a conjunction of literals, effects adds and deletes."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    parameters: tuple[Parameter, ...]
    preconditions: tuple[Literal, ...]
    add: tuple[Literal, ...]
    delete: tuple[Literal, ...]


class Domain(BaseModel):
    """A domain: types with their parent (`object` at the root), constants, predicates, schemas."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    types: dict[str, str | None]
    constants: dict[str, str] = Field(default_factory=dict)
    predicates: tuple[Predicate, ...]
    schemas: tuple[Schema, ...]

    def schema_named(self, name: str) -> Schema | None:
        """The action schema called `name`, if the domain has one."""
        return next((s for s in self.schemas if s.name == name), None)

    def is_a(self, type_: str, ancestor: str) -> bool:
        """Whether `type_` is `ancestor` or below it."""
        current: str | None = type_
        while current is not None:
            if current == ancestor:
                return True
            current = self.types.get(current)
        return ancestor == "object"


class Problem(BaseModel):
    """A problem: typed objects (domain constants included), initial facts, goal literals."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    objects: dict[str, str]
    init: frozenset[Fact]
    goal: tuple[Literal, ...]

    def objects_of(self, domain: Domain, type_: str) -> list[str]:
        """Objects of `type_` or a subtype, sorted."""
        return sorted(o for o, t in self.objects.items() if domain.is_a(t, type_))


class GroundAction(BaseModel):
    """One step of a plan: an action name and its objects, lower-cased."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    args: tuple[str, ...]

    def text(self) -> str:
        return f"({' '.join((self.name, *self.args))})"
