"""Run folders of recorded answers: one results line per instance, in the schema of any run, marked as recorded."""

from __future__ import annotations

from datetime import UTC, datetime
from pathlib import Path

from csp.provenance import RoleModel
from csp.run.external import RecordedOrigin
from csp.run.results import RESULTS_FILE, ResultRecord, ResultsFile
from csp.tasks.base import Instance, Verdict
from csp.tasks.store import BenchmarkId

METHOD = "recorded"


def method_label(source: str, prompt: str) -> str:
    """The label reports group a recorded run by: the harness and its prompt file (recorded[planbench:task_1_...])."""
    return f"{METHOD}[{source}:{prompt}]"


def _missing(reading: str) -> Verdict:
    return Verdict.fail("not_recorded", f"the file stores no {reading}")


def recorded_record(instance: Instance, origin: RecordedOrigin, model: str, benchmark: BenchmarkId, *,
                    strict: Verdict | None = None, paper: Verdict | None = None) -> ResultRecord:
    """The results line of a recorded answer. Unless given, strict is csp's verdict on the raw response read by
    csp, paper its verdict on the harness's extracted plan (the published pipeline's reading)."""
    raw, extracted = origin.reading("raw"), origin.reading("extracted")
    strict = strict or (raw.verdict if raw else _missing("response"))
    paper = paper or (extracted.verdict if extracted else _missing("extracted plan"))
    return ResultRecord(
        instance_id=instance.id, task=instance.task, tier=instance.tier, split="test", source=instance.origin(),
        method=METHOD, model=model, is_oracle=False, roles={"task": RoleModel(id=model, name=model, oracle=False)},
        method_label=method_label(origin.source, origin.prompt), finished_at=datetime.now(UTC),
        strict=strict, paper=paper, success_strict=strict.valid, success_paper=paper.valid,
        ratio=strict.metrics.get("ratio"), stop_reason="recorded", benchmark_version=benchmark.version,
        instances_hash=benchmark.instances_hash, isolation="none: recorded elsewhere, no program ran here",
        recorded=origin)


class RecordedRun:
    """A run folder being filled with recorded answers; answers already recorded there are kept, not redone."""

    def __init__(self, folder: Path):
        self.folder = folder
        self.results = ResultsFile(folder / RESULTS_FILE)
        self.done = self.results.finished_ids()

    def add(self, record: ResultRecord) -> bool:
        """Append the record unless its instance is already there; whether it was appended."""
        if record.instance_id in self.done:
            return False
        self.results.append(record)
        self.done.add(record.instance_id)
        return True
