"""The question text of a PDDL instance: the domain and problem in plain language, raw PDDL optional."""

from __future__ import annotations

from csp.tasks.pddl.models import Domain, Literal, Parameter, Problem, Schema


def _var(name: str) -> str:
    return name.lstrip("?")


def fact(atom: tuple[str, ...]) -> str:
    """A ground fact as `pred(a, b)`."""
    return f"{atom[0]}({', '.join(atom[1:])})"


def _literal(lit: Literal) -> str:
    args = [_var(a) for a in lit.args]
    if lit.predicate == "=":
        return f"{args[0]} and {args[1]} are {'the same object' if lit.positive else 'different objects'}"
    text = f"{lit.predicate}({', '.join(args)})"
    return f"{text} is true" if lit.positive else f"{text} is false"


def _params(params: tuple[Parameter, ...]) -> str:
    return ", ".join(f"{_var(p.name)} is a {p.type}" for p in params) or "no objects"


def _schema(schema: Schema) -> str:
    head = f"({' '.join([schema.name, *(_var(p.name) for p in schema.parameters)])})"
    pre = "; ".join(_literal(lit) for lit in schema.preconditions) or "always"
    effects = [f"{_literal(lit)}" for lit in schema.add]
    effects += [f"{lit.predicate}({', '.join(_var(a) for a in lit.args)}) becomes false" for lit in schema.delete]
    effects = [e.replace(" is true", " becomes true") for e in effects]
    where = f" where {_params(schema.parameters)}" if schema.parameters else ""
    return (f"- {head}{where}.\n"
            f"  Possible only when: {pre}.\n"
            f"  Afterwards: {'; '.join(effects) or 'nothing changes'}; every other fact stays as it was.")


def _types(domain: Domain) -> str:
    lines = []
    for t, parent in sorted(domain.types.items()):
        if t == "object":
            continue
        lines.append(f"{t} (a kind of {parent})" if parent and parent != "object" else t)
    return ", ".join(lines) or "object (untyped)"


def render(domain: Domain, problem: Problem, name: str, *, domain_text: str | None = None,
           problem_text: str | None = None) -> str:
    """The prompt: types, predicates, actions in words, objects, initial state, goal, answer format."""
    predicates = "\n".join(f"- {p.name}({', '.join(_var(a.name) for a in p.parameters)})"
                           + (f", where {_params(p.parameters)}" if p.parameters else "") for p in domain.predicates)
    by_type: dict[str, list[str]] = {}
    for obj, t in sorted(problem.objects.items()):
        by_type.setdefault(t, []).append(obj)
    objects = "\n".join(f"- {t}: {', '.join(objs)}" for t, objs in sorted(by_type.items()))
    init = "\n".join(f"- {fact(a)}" for a in sorted(problem.init))
    goal = "\n".join(f"- {_literal(lit)}" for lit in problem.goal)
    example = domain.schemas[0]
    sample = f"({' '.join([example.name, *(f'<{p.type}>' for p in example.parameters)])})"
    text = (
        f"Planning task ({name}). The world is described by facts; a fact is either true or false.\n\n"
        f"Types of objects: {_types(domain)}.\n\n"
        f"Facts (predicates):\n{predicates}\n\n"
        f"Actions (each takes the listed objects in this order):\n"
        + "\n".join(_schema(s) for s in domain.schemas) + "\n\n"
        f"Objects:\n{objects}\n\n"
        f"Initial state (these facts are true, every other fact is false):\n{init}\n\n"
        f"Goal (all of these must hold at the end):\n{goal}\n\n"
        "Find a sequence of actions, each possible in the state it is taken in, that reaches the goal, with "
        "as few actions as possible.\n\n"
        f"Answer format: one action per line, the action name followed by its objects in parentheses, e.g. "
        f"{sample} with real object names. Wrap your final answer in <<< and >>>."
    )
    if domain_text is not None and problem_text is not None:
        text += f"\n\nThe same task in PDDL.\nDomain:\n{domain_text.strip()}\n\nProblem:\n{problem_text.strip()}"
    return text
