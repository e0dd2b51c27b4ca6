"""Why the step-wise oracle left an instance unsolved, as the results record carries it (csp.oracle.shortfall finds it)."""

from __future__ import annotations

from pydantic import BaseModel, Field


class Unsolved(BaseModel):
    """Why the step-wise oracle did not solve an instance within the step limit."""

    proven: bool = Field(description="true when no step-wise run can solve it within the step limit")
    reason: str = Field(description="one line: the bound and the limit, or what the oracle did")
    step_limit: int = Field(description="the joint steps the run could take")
    steps_needed: int | None = Field(default=None, description="a proven lower bound on the joint steps, if known")

    def line(self) -> str:
        """`proven: ...` or `not proven: ...`."""
        return f"{'proven' if self.proven else 'not proven'}: {self.reason}"
