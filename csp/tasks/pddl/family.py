"""A PDDL task family: a domain file beside its instances, each instance a problem text."""

from __future__ import annotations

import functools
import random
import re
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, RootModel, SerializerFunctionWrapHandler, model_serializer

from csp.tasks.base import (
    Action,
    ConfigurableTask,
    FactTask,
    FamilyOffers,
    IllegalAction,
    Instance,
    MysteryTask,
    ParseError,
    Reference,
    RejectedInstance,
    ReplayableTask,
    Scoring,
    Task,
    TaskSpec,
    Verdict,
)
from csp.tasks.facts import FactChanges
from csp.tasks.offers import MutationHook
from csp.tasks.pddl import grounding, prompt, references
from csp.tasks.pddl.answer import PddlPlan, parse_plan, plan_text, read_action
from csp.tasks.pddl.grounding import Illegal, State
from csp.tasks.pddl.models import Domain, GroundAction, Problem
from csp.tasks.pddl.reader import read, read_domain
from csp.tasks.pddl.validator import validate
from csp.tasks.store import SpecError

_KEYWORDS = {"define", "domain", "problem", "action", "parameters", "precondition", "effect", "and", "not",
             "object", "either", "types", "objects", "init", "goal", "predicates", "requirements", "constants"}
_WORD = re.compile(r"[A-Za-z]+")
NATIVE = "native_"  # a generator `native_<family>`: that family's instances, through its PDDL encoding


class UnknownGenerator(SpecError):
    """A family whose spec names no generator (an imported family): it cannot be regenerated."""


class PddlTier(RootModel[dict[str, int]]):
    """One tier of the spec: the generator's object counts by parameter name (an imported family's object range)."""


class ProofFallback(BaseModel):
    """A second, slower search that proves optimality where the first search does not."""

    model_config = ConfigDict(extra="forbid")

    search: str
    budget_s: float


class PddlLimits(BaseModel):
    """The spec's limits: the generator (none for an imported family) and the reference search budgets."""

    model_config = ConfigDict(extra="forbid")

    generator: str | None = None
    reference_budget_s: float = references.DEFAULT_BUDGET_S
    proof_fallback: ProofFallback | None = None


class PddlInstance(Instance):
    """One problem of a PDDL family: its problem text, how many objects it has (the tier measure) and, when
    imported, the file it came from."""

    problem: str
    objects: int
    source: str | None = Field(default=None, description="the imported problem file's name (instance-17.pddl)")

    def origin(self) -> str | None:
        return self.source

    def names(self) -> tuple[str, ...]:
        """The id, and for an imported problem its file's name with and without `.pddl`."""
        if self.source is None:
            return (self.id,)
        return (self.id, self.source, self.source.removesuffix(".pddl"))

    @model_serializer(mode="wrap")
    def _source_only_when_known(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        # Instances made before sources were kept serialise as they did, so their benchmark hash holds.
        data: dict[str, Any] = handler(self)
        if self.source is None:
            data.pop("source", None)
        return data


def domain_file(task_name: str) -> Path:
    """Where a family's domain lives: `tasks/<name>/domain.pddl`."""
    from csp.tasks.store import tasks_root

    return tasks_root() / task_name / "domain.pddl"


@functools.lru_cache(maxsize=32)
def _domain_text(path: str, mtime: float) -> str:
    """The domain file's text; `mtime` is unused here but part of the cache key, so an edited file is read again."""
    return Path(path).read_text()


# The family's optional modules import this one, so `offers` names them by a loader that imports on first use.
def _mutations() -> MutationHook:
    from csp.tasks.pddl import mutations

    return mutations.canonical_mutations


class PddlTask(Task[PddlInstance, PddlPlan], ReplayableTask[PddlInstance, PddlPlan], MysteryTask[PddlInstance],
               FactTask[PddlInstance], ConfigurableTask):
    """Any STRIPS domain with typing, negative preconditions and equality, as a task family."""

    offers = FamilyOffers(mutations=_mutations)

    instance_model = PddlInstance
    plan_model = PddlPlan
    tier_model = PddlTier
    limits_model = PddlLimits
    step_limit = 50

    def __init__(self, name: str, *, pddl_in_prompt: bool = False):
        self.name = name  # type: ignore[misc]  # one class serves every PDDL family
        self.title = f"PDDL {name.removeprefix('pddl_').replace('_', ' ').title()}"  # type: ignore[misc]  # as name
        self.pddl_in_prompt = pddl_in_prompt

    def configure(self, **options: Any) -> PddlTask:
        """The family with run options of `conf/task` applied (`pddl_in_prompt`)."""
        return PddlTask(self.name, pddl_in_prompt=bool(options.get("pddl_in_prompt", self.pddl_in_prompt)))

    # -- the domain and problem ---------------------------------------------------------------
    @property
    def domain_text(self) -> str:
        path = domain_file(self.name)
        return _domain_text(str(path), path.stat().st_mtime)

    @property
    def domain(self) -> Domain:
        return read_domain(self.domain_text, str(domain_file(self.name)))

    def model(self, instance: PddlInstance) -> tuple[Domain, Problem]:
        """The typed domain and problem of an instance."""
        return read(self.domain_text, instance.problem)

    # -- the six questions ----------------------------------------------------------------------
    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> PddlInstance:
        from csp.tasks.pddl.generators import GENERATORS

        name = spec.limits_as(PddlLimits).generator
        if name is not None and name.startswith(NATIVE):
            seed, text = _native_problem(name.removeprefix(NATIVE), tier, seed, instance_id)
        elif name in GENERATORS:
            text = GENERATORS[name](dict(spec.tier_params(tier, PddlTier).root), random.Random(seed))
        else:
            raise UnknownGenerator(f"{self.name} has no generator (limits.generator); its instances are "
                                   f"imported problem files")
        inst = PddlInstance(task=self.name, id=instance_id, tier=tier, seed=seed, problem=text, objects=0)
        domain, problem = self.model(inst)
        if grounding.goal_unmet(problem, frozenset(problem.init)) is None:
            raise RejectedInstance("the initial state already satisfies the goal")
        return inst.model_copy(update={"objects": len(problem.objects)})

    def prompt(self, instance: PddlInstance) -> str:
        domain, problem = self.model(instance)
        raw = (self.domain_text, instance.problem) if self.pddl_in_prompt else (None, None)
        return prompt.render(domain, problem, self.name, domain_text=raw[0], problem_text=raw[1])

    def mystery_vocabulary(self, instance: PddlInstance) -> list[str]:
        """The words of predicate, action, type and object names (PDDL keywords kept)."""
        domain, problem = self.model(instance)
        names = [p.name for p in domain.predicates] + [s.name for s in domain.schemas]
        names += [t for t in domain.types if t != "object"] + list(problem.objects)
        return sorted({w for n in names for w in _WORD.findall(n) if w.lower() not in _KEYWORDS})

    def parse(self, text: str) -> PddlPlan | ParseError:
        return parse_plan(text)

    def validate(self, instance: PddlInstance, plan: PddlPlan, scoring: Scoring = Scoring.STRICT) -> Verdict:
        # PDDL families have no published checker: paper scoring is the strict validator.
        domain, problem = self.model(instance)
        return validate(domain, problem, plan.steps)

    def solve(self, instance: PddlInstance, budget_s: float | None = None) -> Reference:
        from csp.tasks.store import load_spec

        limits = load_spec(self.name).limits_as(PddlLimits)
        if budget_s is None:
            budget_s = limits.reference_budget_s
        proof = limits.proof_fallback
        fallback = (proof.search, proof.budget_s) if proof is not None else None
        reference, _steps = references.solve(self.domain_text, instance.problem, budget_s, fallback)
        return reference

    def format_answer(self, instance: PddlInstance, plan: PddlPlan) -> str:
        return plan_text(plan.steps)

    # -- incremental interface ------------------------------------------------------------------
    def initial_state(self, instance: PddlInstance) -> State:
        return frozenset(self.model(instance)[1].init)

    def legal_actions(self, instance: PddlInstance, state: State) -> list[Action]:
        domain, problem = self.model(instance)
        return [Action(text=a.text(), data=(a.name, *a.args)) for a in grounding.applicable(domain, problem, state)]

    def apply_step(self, instance: PddlInstance, state: State, actions: list[Action]) -> State:
        if len(actions) != 1:
            raise IllegalAction("malformed", f"one action per step, got {len(actions)}")
        action = _ground(actions[0])
        if action is None:
            raise IllegalAction("malformed", f"not an action of the form (action obj1 ...): {actions[0].text!r}")
        domain, problem = self.model(instance)
        try:
            return grounding.apply(domain, problem, state, action)
        except Illegal as err:
            raise IllegalAction(err.code, err.message) from err

    def is_goal(self, instance: PddlInstance, state: State) -> bool:
        return grounding.goal_unmet(self.model(instance)[1], state) is None

    def distance_to_goal(self, instance: PddlInstance, state: State) -> float:
        """Goal literals that do not hold yet."""
        problem = self.model(instance)[1]
        return float(sum(not grounding.holds(lit, {}, state) for lit in problem.goal))

    def assemble(self, instance: PddlInstance, steps: list[list[Action]]) -> str:
        return "\n".join(a.text for step in steps for a in step)

    def describe_state(self, instance: PddlInstance, state: State) -> str:
        return "true facts: " + ", ".join(prompt.fact(a) for a in sorted(state))

    def plan_facts(self, instance: PddlInstance, answer: str | None) -> FactChanges:
        from csp.tasks.pddl.facts import fact_changes  # it reads the drawing, which imports this module

        return fact_changes(self, instance, answer)

    def plan_steps(self, instance: PddlInstance, plan: PddlPlan) -> list[list[Action]]:
        return [[Action(text=a.text(), data=(a.name, *a.args))] for a in plan.steps]


def _native_problem(family: str, tier: int, seed: int, instance_id: str) -> tuple[int, str]:
    """The seed and PDDL problem of the native family's instance of the same id, through its encoding: the same
    problem, so the same optimal cost."""
    from csp.tasks.base import get_task
    from csp.tasks.pddl.encoding import encoding_of
    from csp.tasks.store import find_instance_of, load_spec

    native_task = get_task(family)
    encoding = encoding_of(native_task)
    if encoding is None:
        raise UnknownGenerator(f"{family} offers no PDDL encoding to generate from")
    if instance_id.startswith(("train_", "dev_")):
        # A generated split: a fresh native problem from this split's seed (distinct from the test
        # instances up to symmetry, as every generated split is), in PDDL.
        native = native_task.generate(load_spec(family), tier, seed, instance_id)
    else:
        native = find_instance_of(native_task.instance_model, family, instance_id)
    return native.seed, encoding.problem(native)


def _ground(action: Action) -> GroundAction | None:
    data = action.data
    if isinstance(data, tuple | list) and data and all(isinstance(x, str) for x in data):
        return GroundAction(name=data[0].lower(), args=tuple(x.lower() for x in data[1:]))
    return read_action(action.text)


def family_names() -> list[str]:
    """Every family with a spec and a domain file under `tasks/`."""
    from csp.tasks.store import tasks_root

    root = tasks_root()
    return sorted(p.parent.name for p in root.glob("*/domain.pddl") if (root / f"{p.parent.name}.yaml").is_file())


def family(name: str) -> PddlTask | None:
    """The PDDL family `name`, or None when `tasks/` holds no such family."""
    return PddlTask(name) if name in family_names() else None
