"""Agreement of csp's verdicts with the external judge's (VAL's), per recorded run, every disagreement with its cause.

A disagreement on the extracted plan is one on *legality* when csp accepts what VAL rejects, or rejects
on a precondition or the goal what VAL accepts: both judge the same actions of the same problem, so
it would be a validator fault. csp rejecting for the *format* (an unknown action or object, a malformed
line) is a reading difference. On the raw response csp reads the text itself, so a disagreement there
says how csp's reading differs from PlanBench's translation.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable
from pathlib import Path

from pydantic import BaseModel, Field

from csp.run.external import Reading
from csp.run.results import RESULTS_FILE, ResultRecord, ResultsFile

LEGALITY = {"precondition_unsatisfied", "goal_not_reached", "ok"}
_CAUSES = {
    ("extracted", "csp accepts"): "validator fault: csp accepts a plan VAL rejects",
    ("extracted", "precondition_unsatisfied"): "validator fault: csp finds a precondition VAL does not",
    ("extracted", "goal_not_reached"): "validator fault: csp finds the goal unmet, VAL met",
    ("raw", "csp accepts"): "csp reads a valid plan where PlanBench's translation does not: mostly a response "
                            "stating its plan twice (the translation joins both statements, csp reads the last), "
                            "else a line the translation drops",
    ("raw", "malformed"): "the response words an action other than the set's sentence; csp does not guess, "
                          "PlanBench's translation repairs or drops the line",
    ("raw", "precondition_unsatisfied"): "csp reads a line PlanBench's translation drops or reads otherwise, "
                                         "and that action is illegal",
    ("raw", "goal_not_reached"): "csp reads fewer or other actions than PlanBench's translation",
}


class Disagreement(BaseModel):
    """One answer judged otherwise by csp and by the external judge."""

    instance_id: str
    source: str | None
    reading: Reading
    csp: str = Field(description="csp's verdict code (ok when it accepts)")
    csp_message: str
    external: bool | None
    cause: str
    independent: bool | None = Field(default=None, description="unified-planning's validator on the same actions")

    @property
    def kind(self) -> str:
        """legality or format (module docstring)."""
        return "legality" if self.reading == "extracted" and self.csp in LEGALITY else "format"


class Agreement(BaseModel):
    """One recorded run against its external labels."""

    folder: Path
    file: str
    model: str
    prompt: str
    answers: int
    labelled: int = Field(description="answers with an external label")
    external_accepts: int
    csp_accepts: dict[str, int] = Field(description="by reading: extracted, raw")
    judged: dict[str, int] = Field(description="by reading: labelled answers the reading was made of")
    agree: dict[str, int] = Field(description="by reading: csp's verdict equals the label")
    disagreements: list[Disagreement]
    comparable: bool = True
    why_not: str = ""

    def classes(self, reading: Reading) -> Counter[str]:
        """Disagreements of one reading by direction and csp's code."""
        return Counter(f"{d.csp} vs VAL {'accepts' if d.external else 'rejects'}" for d in self.disagreements
                       if d.reading == reading)

    @property
    def legality(self) -> int:
        """Disagreements on legality on the extracted plan (the goal: none)."""
        return sum(d.kind == "legality" for d in self.disagreements)

    @property
    def legality_confirmed(self) -> int:
        """Legality disagreements where unified-planning's validator judges as csp does: the label is not the
        stored plan's, not a fault of csp's validator."""
        return sum(d.kind == "legality" and d.independent == (d.csp == "ok") for d in self.disagreements)


def _cause(reading: Reading, code: str, independent: bool | None) -> str:
    if independent is not None and independent == (code == "ok"):
        return ("the label does not fit the stored plan: unified-planning's validator judges these actions as csp "
                "does")
    key = "csp accepts" if code == "ok" else code
    return _CAUSES.get((reading, key), f"csp rejects the {reading} reading ({code}) where VAL accepts")


def agreement_of(folder: Path, records: list[ResultRecord]) -> Agreement | None:
    """The agreement table of one recorded run folder (None when it holds no recorded answers)."""
    recorded = [r for r in records if r.recorded is not None]
    if not recorded:
        return None
    first = recorded[0].recorded
    assert first is not None
    accepts: Counter[str] = Counter()
    agree: Counter[str] = Counter()
    judged: Counter[str] = Counter()
    out: list[Disagreement] = []
    for record in recorded:
        origin = record.recorded
        assert origin is not None
        for verdict_of in origin.readings:
            accepts[verdict_of.reading] += verdict_of.verdict.valid
            if origin.external_label is None:
                continue
            judged[verdict_of.reading] += 1
            if verdict_of.verdict.valid == origin.external_label:
                agree[verdict_of.reading] += 1
                continue
            out.append(Disagreement(instance_id=record.instance_id, source=record.source, reading=verdict_of.reading,
                                    csp=verdict_of.verdict.code, csp_message=verdict_of.verdict.message,
                                    external=origin.external_label, cause=_cause(verdict_of.reading, verdict_of.verdict.code,
                                                 verdict_of.independent_valid),
                                    independent=verdict_of.independent_valid))
    comparable, why = first.comparable, first.why_not_comparable
    # Content decides too: a stored plan naming what the problem lacks, where VAL accepted, is not VAL's plan.
    accepted = [r.recorded.reading("extracted") for r in recorded if r.recorded and r.recorded.external_label]
    unknown = sum(1 for e in accepted if e is not None and e.verdict.code in {"unknown_object", "unknown_action"})
    if comparable and accepted and unknown * 2 > len(accepted):
        comparable, why = False, (f"{unknown} of {len(accepted)} plans VAL accepted name actions or objects the "
                                  "problem lacks: the stored plan is not the one VAL judged")
    return Agreement(folder=folder, file=first.file, model=recorded[0].model, prompt=first.prompt,
                     answers=len(recorded), labelled=sum(r.recorded.external_label is not None for r in recorded
                                                         if r.recorded),
                     external_accepts=sum(bool(r.recorded and r.recorded.external_label) for r in recorded),
                     csp_accepts=dict(accepts), judged=dict(judged), agree=dict(agree), disagreements=out, comparable=comparable,
                     why_not=why)


def agreements(folders: Iterable[Path]) -> list[Agreement]:
    """The agreement table of every recorded run folder given."""
    tables = [agreement_of(f, ResultsFile(f / RESULTS_FILE).read()) for f in folders]
    return [t for t in tables if t is not None]


def recorded_folders(root: Path) -> list[Path]:
    """Every run folder below `root`, sorted."""
    return sorted(p.parent for p in root.rglob(RESULTS_FILE))


def agreement_lines(folders: Iterable[Path]) -> list[str]:
    """One line per recorded run folder (answers, VAL accepts, csp accepts and agreement per reading, legality
    disagreements), then a total line."""
    tables = agreements(folders)
    lines = []
    for t in tables:
        note = "" if t.comparable else f"; NOT COMPARED: {t.why_not}"
        lines.append(f"{t.file}: {t.answers} answers, VAL accepts {t.external_accepts}; extracted: csp accepts "
                     f"{t.csp_accepts.get('extracted', 0)}, agrees {t.agree.get('extracted', 0)}/{t.judged.get('extracted', 0)}; "
                     f"raw: csp accepts {t.csp_accepts.get('raw', 0)}, agrees {t.agree.get('raw', 0)}/"
                     f"{t.judged.get('raw', 0)}; legality disagreements {t.legality}"
                     f"{f' (unified-planning sides with csp on {t.legality_confirmed})' if t.legality else ''}{note}")
    compared = [t for t in tables if t.comparable]
    lines.append(f"{len(tables)} recorded runs ({len(compared)} compared): {sum(t.answers for t in compared)} answers, "
                 f"extracted agrees on {sum(t.agree.get('extracted', 0) for t in compared)}, raw on "
                 f"{sum(t.agree.get('raw', 0) for t in compared)}, legality disagreements "
                 f"{sum(t.legality for t in compared)}")
    return lines
