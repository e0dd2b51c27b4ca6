"""Prompt variants: `plain` (the task's own text) and `mystery` (entities, actions and predicates renamed).

A variant is a wrapper around a task: prompt text in, renamed prompt out; answer text in, mapped
back to the plain vocabulary out. Validators, references and costs are the task's own.
"""

from csp.variants.base import VARIANTS, Variant, VariantName, get_variant
from csp.variants.view import VariantTask, view_of

__all__ = ["VARIANTS", "Variant", "VariantName", "VariantTask", "get_variant", "view_of"]
