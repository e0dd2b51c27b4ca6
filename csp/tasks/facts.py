"""A plan told as facts, for an instance page: the facts no action changes once, the others at the start,
then what each step added and deleted (rather than every true fact at every step)."""

from __future__ import annotations

from pydantic import BaseModel


class StepChange(BaseModel):
    """One step of the plan: its heading, the facts it made true and false, or why it was illegal."""

    heading: str
    added: list[str]
    deleted: list[str]
    note: str = ""


class FactChanges(BaseModel):
    """The plan's facts as a reader wants them: static ones once, the initial others, then the changes."""

    static: list[str]
    initial: list[str]
    steps: list[StepChange]
