"""PDDL task families: any STRIPS domain (typing, negative preconditions, equality) as a benchmark task."""

from csp.tasks.base import register_family
from csp.tasks.pddl.family import PddlTask, family, family_names

register_family(family_names, family)

__all__ = ["PddlTask", "family", "family_names"]
