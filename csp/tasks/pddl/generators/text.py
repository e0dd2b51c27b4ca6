"""Writing a problem file from its parts."""

from __future__ import annotations

from collections.abc import Sequence

Atom = tuple[str, ...]


def problem_text(name: str, domain: str, objects: dict[str, list[str]], init: Sequence[Atom], goal: Sequence[Atom]) -> str:
    """A PDDL problem: objects grouped by type, one fact per line."""
    objs = "\n".join(f"    {' '.join(names)} - {t}" for t, names in objects.items() if names)
    facts = "\n".join(f"    ({' '.join(a)})" for a in init)
    goals = "\n".join(f"      ({' '.join(a)})" for a in goal)
    return (f"(define (problem {name})\n  (:domain {domain})\n  (:objects\n{objs})\n  (:init\n{facts})\n"
            f"  (:goal (and\n{goals})))\n")
