"""Canonical mutations of a valid plan: those every motion task shares (see `csp.tasks.mutation`)."""

from csp.tasks.motion_mutations import canonical_mutations

__all__ = ["canonical_mutations"]
