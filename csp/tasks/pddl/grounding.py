"""Ground actions against a problem: legality with the first failing rule, successor states, and
the applicable ground actions of a state (the step-wise interface's candidates)."""

from __future__ import annotations

from collections.abc import Iterator

from csp.tasks.pddl.models import Domain, Fact, GroundAction, Literal, Problem, Schema

State = frozenset[Fact]


class Illegal(Exception):
    """A ground action that cannot be applied: the rule code and a one-line reason."""

    def __init__(self, code: str, message: str):
        super().__init__(message)
        self.code = code
        self.message = message
        self.step: int | None = None  # the plan step it broke, once the simulation knows it


def substitute(lit: Literal, binding: dict[str, str]) -> tuple[str, ...]:
    """The literal's atom with parameters replaced by objects (constants stay)."""
    return (lit.predicate, *(binding.get(a, a) for a in lit.args))


def holds(lit: Literal, binding: dict[str, str], state: State) -> bool:
    """Whether the literal holds in `state` under `binding` (`=` compares objects)."""
    atom = substitute(lit, binding)
    value = atom[1] == atom[2] if lit.predicate == "=" else atom in state
    return value == lit.positive


def bind(domain: Domain, problem: Problem, action: GroundAction) -> tuple[Schema, dict[str, str]]:
    """The schema and parameter binding of a ground action; Illegal if it names no legal grounding."""
    schema = domain.schema_named(action.name)
    if schema is None:
        raise Illegal("unknown_action", f"no action {action.name!r}; actions are {', '.join(s.name for s in domain.schemas)}")
    if len(action.args) != len(schema.parameters):
        raise Illegal("wrong_arity", f"{action.name} takes {len(schema.parameters)} objects, got {len(action.args)}")
    binding: dict[str, str] = {}
    for param, obj in zip(schema.parameters, action.args, strict=True):
        if obj not in problem.objects:
            raise Illegal("unknown_object", f"{obj!r} is not an object of this problem")
        if not domain.is_a(problem.objects[obj], param.type):
            raise Illegal("wrong_type", f"{obj} is a {problem.objects[obj]}, but {param.name} of {action.name} "
                          f"must be a {param.type}")
        binding[param.name] = obj
    return schema, binding


def first_unmet(schema: Schema, binding: dict[str, str], state: State) -> Literal | None:
    """The first precondition (in the schema's order) that does not hold, or None."""
    return next((lit for lit in schema.preconditions if not holds(lit, binding, state)), None)


def ground_text(lit: Literal, binding: dict[str, str]) -> str:
    atom = substitute(lit, binding)
    body = f"({' '.join(atom)})"
    return body if lit.positive else f"(not {body})"


def successor(schema: Schema, binding: dict[str, str], state: State) -> State:
    """The state after the action: deletes first, then adds (an atom both deleted and added stays)."""
    deleted = {substitute(lit, binding) for lit in schema.delete}
    added = {substitute(lit, binding) for lit in schema.add}
    return frozenset((state - deleted) | added)


def apply(domain: Domain, problem: Problem, state: State, action: GroundAction) -> State:
    """The state after a legal action; Illegal naming the first rule it breaks."""
    schema, binding = bind(domain, problem, action)
    unmet = first_unmet(schema, binding, state)
    if unmet is not None:
        raise Illegal("precondition_unsatisfied", f"precondition {ground_text(unmet, binding)} "
                      f"does not hold")
    return successor(schema, binding, state)


def goal_unmet(problem: Problem, state: State) -> Literal | None:
    """The first goal literal that does not hold in `state`, or None."""
    return next((lit for lit in problem.goal if not holds(lit, {}, state)), None)


def _extend(schema: Schema, params: list[str], domains: list[list[str]], checks: list[list[Literal]],
            state: State, binding: dict[str, str], k: int) -> Iterator[GroundAction]:
    """Ground actions extending `binding` from parameter `k` on, pruned by the checks bound at each depth."""
    if k == len(params):
        yield GroundAction(name=schema.name, args=tuple(binding[p] for p in params))
        return
    for obj in domains[k]:
        binding[params[k]] = obj
        if all(holds(lit, binding, state) for lit in checks[k]):
            yield from _extend(schema, params, domains, checks, state, binding, k + 1)
    binding.pop(params[k], None)


def applicable(domain: Domain, problem: Problem, state: State) -> Iterator[GroundAction]:
    """Every ground action applicable in `state`, schema by schema, objects in sorted order."""
    for schema in domain.schemas:
        params = [p.name for p in schema.parameters]
        # Each precondition is checked as soon as its last parameter is bound, pruning the search.
        depth = {p: k for k, p in enumerate(params)}
        checks: list[list[Literal]] = [[] for _ in params]
        ready: list[Literal] = []
        for lit in schema.preconditions:
            ks = [depth[a] for a in lit.args if a in depth]
            (checks[max(ks)] if ks else ready).append(lit)
        if not all(holds(lit, {}, state) for lit in ready):
            continue
        domains = [problem.objects_of(domain, p.type) for p in schema.parameters]
        yield from _extend(schema, params, domains, checks, state, {}, 0)
