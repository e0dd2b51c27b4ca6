"""Reading PDDL text into the typed models, through unified-planning's PDDL reader.

Supported: STRIPS with `:typing`, `:negative-preconditions` and `:equality`, unit action costs.
Anything more (conditional effects, quantifiers, disjunctions, numeric fluents, durative actions,
action costs) is refused with an UnsupportedPddl naming the requirement.
"""

from __future__ import annotations

import functools
import threading
import warnings
from pathlib import Path
from typing import Any

from csp.tasks.pddl import up_text
from csp.tasks.pddl.models import Domain, Fact, Literal, Parameter, Predicate, Problem, Schema

# unified-planning problem-kind features a domain may have, and the requirement behind the others.
_ALLOWED = {"ACTION_BASED", "NEGATIVE_CONDITIONS", "EQUALITIES", "FLAT_TYPING", "HIERARCHICAL_TYPING"}
_REQUIREMENT = {
    "CONDITIONAL_EFFECTS": ":conditional-effects", "FORALL_EFFECTS": ":conditional-effects (forall effects)",
    "UNIVERSAL_CONDITIONS": ":universal-preconditions", "EXISTENTIAL_CONDITIONS": ":existential-preconditions",
    "DISJUNCTIVE_CONDITIONS": ":disjunctive-preconditions", "CONTINUOUS_TIME": ":durative-actions",
    "DISCRETE_TIME": ":durative-actions", "NUMERIC_FLUENTS": ":numeric-fluents", "INT_FLUENTS": ":numeric-fluents",
    "REAL_FLUENTS": ":numeric-fluents", "OBJECT_FLUENTS": ":object-fluents", "ACTIONS_COST": ":action-costs",
    "FINAL_VALUE": ":numeric-fluents (metric)", "MAKESPAN": ":durative-actions (makespan metric)",
    "PLAN_LENGTH": "a plan-length metric", "TRAJECTORY_CONSTRAINTS": ":constraints",
    "STATE_INVARIANTS": ":constraints", "HIERARCHICAL": "hierarchical tasks (HDDL)",
    "INCREASE_EFFECTS": ":numeric-fluents", "DECREASE_EFFECTS": ":numeric-fluents",
    "SIMPLE_NUMERIC_PLANNING": ":numeric-fluents", "GENERAL_NUMERIC_PLANNING": ":numeric-fluents",
    "TIMED_EFFECTS": ":timed-initial-literals", "TIMED_GOALS": ":timed-initial-literals",
    "OVERSUBSCRIPTION": "soft goals (oversubscription)",
}
SUPPORTED = "STRIPS with :typing, :negative-preconditions and :equality"


class PddlError(ValueError):
    """PDDL text that cannot be read: one line with the file, the line and what was expected."""


class UnsupportedPddl(PddlError):
    """A domain or problem needing more than STRIPS with typing, negative preconditions and equality."""


def _where(exc: Exception, text: str) -> tuple[int | None, str]:
    """Line and message of a reader error (pyparsing's own, else the line of the first name quoted)."""
    lineno = getattr(exc, "lineno", None)
    msg = getattr(exc, "msg", None) or str(exc)
    if lineno is None:
        import re

        for name in re.findall(r"[\w-]+", msg):
            for k, line in enumerate(text.splitlines(), 1):
                if len(name) > 2 and re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", line):
                    return k, msg.splitlines()[0] if msg else type(exc).__name__
    return lineno, (msg.splitlines()[0] if msg else type(exc).__name__)


def _fail(file: str, text: str, exc: Exception) -> PddlError:
    line, msg = _where(exc, text)
    at = f"line {line}: " if line else ""
    return PddlError(f"{file}: {at}{msg}")


_LOCK = threading.Lock()


@functools.lru_cache(maxsize=1)
def _reader() -> Any:
    # Building the grammar costs more than parsing a problem: one reader serves every parse.
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import get_environment

    # PDDL keeps predicates and actions in separate namespaces (e.g. PDDLGym's `board` is both).
    get_environment().error_used_name = False
    return PDDLReader()


def _checked(text: str, file: str) -> None:
    """One line naming what unified-planning's reader would misreport: an unmatched parenthesis, an unreadable
    requirement."""
    found = up_text.balance_problem(text)
    if found is not None:
        raise PddlError(f"{file}: line {found.line}: {found.message}")
    found = up_text.requirement_problem(text)
    if found is not None:
        raise UnsupportedPddl(f"{file}: line {found.line}: {found.message}; supported is {SUPPORTED}")


def _parse(domain_text: str, problem_text: str | None) -> Any:
    if problem_text is not None:
        problem_text = up_text.rename_clashing_objects(domain_text, up_text.goal_after_init(problem_text))
    with _LOCK, warnings.catch_warnings():  # the reader keeps state while it parses
        warnings.simplefilter("ignore")  # its notes (reused names, deprecations) are not the user's errors
        return _reader().parse_problem_string(domain_text, problem_text)


@functools.lru_cache(maxsize=16)
def _domain_only(domain_text: str, domain_file: str) -> Any:
    _checked(domain_text, domain_file)
    try:
        domain = _parse(domain_text, None)
    except Exception as exc:  # pyparsing and the reader's own errors: one line for the user
        raise _fail(domain_file, domain_text, exc) from exc
    _check_kind(domain, domain_file)
    return domain


@functools.lru_cache(maxsize=64)
def up_problem(domain_text: str, problem_text: str | None, domain_file: str = "domain.pddl",
               problem_file: str = "problem.pddl") -> Any:
    """unified-planning's Problem for the texts; PddlError (one line) when they cannot be read."""
    domain = _domain_only(domain_text, domain_file)
    if problem_text is None:
        return domain
    _checked(problem_text, problem_file)
    try:
        problem = _parse(domain_text, problem_text)
    except Exception as exc:
        raise _fail(problem_file, problem_text, exc) from exc
    _check_kind(problem, problem_file)
    return problem


def _check_kind(problem: Any, file: str) -> None:
    kind = problem.kind
    extra = sorted(f for f in kind.features if f not in _ALLOWED)
    if extra:
        need = _REQUIREMENT.get(extra[0], extra[0].lower())
        raise UnsupportedPddl(f"{file}: needs {need}; supported is {SUPPORTED}")


def _type_name(t: Any) -> str:
    return t.name.lower() if t.is_user_type() else "object"


def _literals(node: Any, params: set[str], where: str) -> list[Literal]:
    """A conjunction of literals as Literal models; anything else is unsupported."""
    if node.is_and():
        return [lit for arg in node.args for lit in _literals(arg, params, where)]
    positive = True
    if node.is_not():
        positive, node = False, node.arg(0)
    if node.is_bool_constant():
        if node.bool_constant_value() == positive:
            return []
        return [Literal(predicate="=", args=("?false", "?true"), positive=True)]  # never holds
    if node.is_fluent_exp():
        return [Literal(predicate=node.fluent().name.lower(), args=tuple(_term(a) for a in node.args),
                        positive=positive)]
    if node.is_equals():
        return [Literal(predicate="=", args=tuple(_term(a) for a in node.args), positive=positive)]
    raise UnsupportedPddl(f"{where}: needs more than a conjunction of literals ({node}); supported is {SUPPORTED}")


def _term(node: Any) -> str:
    if node.is_parameter_exp():
        return "?" + node.parameter().name.lower()
    if node.is_object_exp():
        return up_text.csp_name(node.object().name)
    raise UnsupportedPddl(f"term {node} is neither a parameter nor an object; supported is {SUPPORTED}")


def domain_model(problem: Any) -> Domain:
    """The domain part of a unified-planning Problem as the typed model."""
    types: dict[str, str | None] = {}
    for t in problem.user_types:
        types[t.name.lower()] = t.father.name.lower() if t.father is not None else "object"
    types.setdefault("object", None)
    predicates = tuple(
        Predicate(name=f.name.lower(), parameters=tuple(Parameter(name="?" + p.name.lower(), type=_type_name(p.type))
                                                          for p in f.signature))
        for f in problem.fluents)
    schemas = []
    for a in problem.actions:
        params = tuple(Parameter(name="?" + p.name.lower(), type=_type_name(p.type)) for p in a.parameters)
        names = {p.name for p in params}
        pre = [lit for c in a.preconditions for lit in _literals(c, names, f"action {a.name}")]
        add: list[Literal] = []
        delete: list[Literal] = []
        for e in a.effects:
            if e.is_conditional() or e.is_forall() or not e.value.is_bool_constant():
                raise UnsupportedPddl(f"action {a.name}: needs :conditional-effects; supported is {SUPPORTED}")
            lit = Literal(predicate=e.fluent.fluent().name.lower(), args=tuple(_term(x) for x in e.fluent.args))
            (add if e.value.bool_constant_value() else delete).append(lit)
        schemas.append(Schema(name=a.name.lower(), parameters=params, preconditions=tuple(pre), add=tuple(add),
                              delete=tuple(delete)))
    return Domain(name=(problem.name or "domain").lower(), types=types, predicates=predicates, schemas=tuple(schemas))


def problem_model(problem: Any) -> Problem:
    """The problem part (objects, true initial facts, goal literals) of a unified-planning Problem."""
    objects = {up_text.csp_name(o.name): _type_name(o.type) for o in problem.all_objects}
    init: set[Fact] = set()
    for fluent, value in problem.explicit_initial_values.items():
        if value.is_bool_constant() and value.bool_constant_value():
            init.add((fluent.fluent().name.lower(), *(_term(a) for a in fluent.args)))
    goal = tuple(lit for g in problem.goals for lit in _literals(g, set(), "goal"))
    return Problem(name=(problem.name or "problem").lower(), objects=objects, init=frozenset(init), goal=goal)


@functools.lru_cache(maxsize=1024)
def read(domain_text: str, problem_text: str) -> tuple[Domain, Problem]:
    """The typed domain and problem of PDDL texts (cached: instances are read many times). The domain
    is read by unified-planning; a flat problem by csp.tasks.pddl.problem_text (see there why)."""
    from csp.tasks.pddl.problem_text import read_problem

    domain = read_domain(domain_text)
    problem = read_problem(domain, problem_text)
    if problem is None:
        problem = problem_model(up_problem(domain_text, problem_text))
    return domain, problem


def read_up(domain_text: str, problem_text: str) -> tuple[Domain, Problem]:
    """Both read by unified-planning alone (the reading `read` is checked against)."""
    up = up_problem(domain_text, problem_text)
    return domain_model(up), problem_model(up)


@functools.lru_cache(maxsize=16)
def read_domain(domain_text: str, file: str = "domain.pddl") -> Domain:
    """The typed domain of a domain text alone (its constants included)."""
    up = up_problem(domain_text, None, domain_file=file)
    return domain_model(up).model_copy(update={"constants": {o.name.lower(): _type_name(o.type)
                                                              for o in up.all_objects}})


def read_files(domain: Path, problem: Path) -> tuple[Domain, Problem]:
    """Both files read and checked, with one-line errors naming the file."""
    dtext, ptext = domain.read_text(), problem.read_text()
    up = up_problem(dtext, ptext, str(domain), str(problem))
    return domain_model(up), problem_model(up)
