"""Where a result judged here but answered elsewhere came from: the file, the external verdict, each reading's verdict."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from csp.tasks.base import Verdict

Reading = Literal["extracted", "raw"]


class ReadingVerdict(BaseModel):
    """csp's verdict on one reading of a recorded answer."""

    model_config = ConfigDict(extra="forbid")

    reading: Reading = Field(description="extracted: the harness's own translation into actions (PlanBench's "
                             "extracted_llm_plan); raw: the model's whole response read by csp's reading")
    verdict: Verdict
    steps: int | None = Field(default=None, description="actions read (None when the reading failed)")
    independent_valid: bool | None = Field(default=None, description="unified-planning's plan validator on the "
                                           "same actions, asked where csp and the external judge differ on legality")


class RecordedOrigin(BaseModel):
    """A result whose answer was recorded elsewhere: not run here, so no tokens and no cost; judged by csp."""

    model_config = ConfigDict(extra="forbid")

    source: str = Field(description="the harness: planbench, or answers (a JSONL of any harness)")
    file: str = Field(description="the result file, relative to the folder it was read from")
    prompt: str = Field(description="the prompt style, as the file names it")
    line: int | None = Field(default=None, description="the answer's line in a JSONL answers file")
    external_label: bool | None = Field(default=None, description="the harness's own verdict (PlanBench: VAL's)")
    external_judge: str = Field(default="VAL", description="who gave external_label")
    readings: list[ReadingVerdict] = Field(default_factory=list)
    comparable: bool = Field(default=True, description="false when the stored plan is not what the external "
                             "judge judged (back-prompting and state-tracking logs)")
    why_not_comparable: str = ""

    def reading(self, name: Reading) -> ReadingVerdict | None:
        """The verdict of one reading, if it was made."""
        return next((r for r in self.readings if r.reading == name), None)
