"""Blocksworld's data: the spec's tier and limits, an instance's stacks and an answer's moves."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict

from csp.tasks.base import Instance, Plan

Stacks = tuple[tuple[str, ...], ...]


class BlocksworldTier(BaseModel):
    """One tier of the spec: how many blocks on how many stacks."""

    model_config = ConfigDict(extra="forbid")

    blocks: int
    stacks: int


class BlocksworldLimits(BaseModel):
    """The spec's limits: how many goal towers every instance has."""

    model_config = ConfigDict(extra="forbid")

    goal_stacks: int = 3


class BlocksworldInstance(Instance):
    """Stacks listed bottom to top; `goal` names the goal stacks, later initial stacks end empty."""

    initial: list[list[str]]
    goal: list[list[str]]

    @property
    def n_stacks(self) -> int:
        """Number of stacks (goal stacks first, then those that must end empty)."""
        return len(self.initial)

    def blocks(self) -> list[str]:
        """Every block name, sorted."""
        return sorted(b for stack in self.initial for b in stack)

    def goal_stacks(self) -> Stacks:
        """The goal padded with empty stacks to the number of initial stacks."""
        return tuple(tuple(self.goal[s]) if s < len(self.goal) else () for s in range(self.n_stacks))


class BlockMove(BaseModel):
    """One move as written: tokens are resolved (and judged) by the validator."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    block: str
    source: str
    dest: str


class BlocksworldPlan(Plan):
    """The moves of an answer, in order."""

    moves: list[BlockMove]
