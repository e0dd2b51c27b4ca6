"""A fast reading of problem files already checked by unified-planning's reader.

unified-planning re-parses the whole domain with every problem, which costs about 0.2 s per problem;
prompts of all instances (the oracle builds 140 at start) would spend most of a run there. Problems
of the supported fragment are flat (typed objects, ground atoms, a conjunction of literals), so
they are read here; anything else returns None and the caller uses unified-planning's reader.
`csp.tasks.pddl.crosscheck` checks that both readings agree on every stored instance.
"""

from __future__ import annotations

import re
from typing import Any

from csp.tasks.pddl.models import Domain, Fact, Literal, Problem

_TOKEN = re.compile(r"\(|\)|[^\s()]+")
Sexp = Any  # a name, or a list of S-expressions


def _sexp(text: str) -> Sexp | None:
    tokens = _TOKEN.findall(re.sub(r";[^\n]*", "", text).lower())
    stack: list[list[Sexp]] = [[]]
    for tok in tokens:
        if tok == "(":
            stack.append([])
        elif tok == ")":
            if len(stack) < 2:
                return None
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(tok)
    return stack[0][0] if len(stack) == 1 and len(stack[0]) == 1 else None


def _typed(items: list[Sexp]) -> dict[str, str] | None:
    out: dict[str, str] = {}
    pending: list[str] = []
    k = 0
    while k < len(items):
        item = items[k]
        if not isinstance(item, str):
            return None
        if item == "-":
            kind = items[k + 1] if k + 1 < len(items) else None
            if not isinstance(kind, str):
                return None
            out.update(dict.fromkeys(pending, kind))
            pending, k = [], k + 2
            continue
        pending.append(item)
        k += 1
    out.update(dict.fromkeys(pending, "object"))
    return out


def _atom(item: Sexp) -> tuple[str, ...] | None:
    if isinstance(item, list) and item and all(isinstance(x, str) for x in item) and item[0] not in {"and", "not"}:
        return tuple(item)
    return None


def _literal(item: Sexp) -> Literal | None:
    positive = True
    if isinstance(item, list) and len(item) == 2 and item[0] == "not":
        positive, item = False, item[1]
    atom = _atom(item)
    return None if atom is None else Literal(predicate=atom[0], args=atom[1:], positive=positive)


def read_problem(domain: Domain, text: str) -> Problem | None:
    """The problem model of a flat STRIPS problem text, or None when it is not one."""
    tree = _sexp(text)
    if not isinstance(tree, list) or tree[:1] != ["define"]:
        return None
    name, objects, init, goal = "problem", dict(domain.constants), set(), None
    for part in tree[1:]:
        if not isinstance(part, list) or not part or not isinstance(part[0], str):
            return None
        head, body = part[0], part[1:]
        if head == "problem" and len(body) == 1 and isinstance(body[0], str):
            name = body[0]
        elif head == ":domain":
            continue
        elif head == ":objects":
            typed = _typed(body)
            if typed is None:
                return None
            objects.update(typed)
        elif head == ":init":
            for item in body:
                atom = _atom(item)
                if atom is None or atom[0] == "=":
                    return None
                init.add(atom)
        elif head == ":goal" and len(body) == 1:
            g = body[0]
            items = g[1:] if isinstance(g, list) and g[:1] == ["and"] else [g]
            goal = [_literal(x) for x in items]
            if any(lit is None for lit in goal):
                return None
        else:
            return None  # :requirements, :metric, :constraints, ...: the full reader decides
    if goal is None:
        return None
    facts: frozenset[Fact] = frozenset(init)
    return Problem(name=name, objects=objects, init=facts, goal=tuple(goal))
