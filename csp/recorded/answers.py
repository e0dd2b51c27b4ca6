"""Answers recorded by any other harness, one JSON object per line, judged into run folders (one per model).

A line: `{"instance": "t1_00" | "instance-17", "answer": "...", "model": "...", "label": true, "prompt": "..."}`;
`instance` (also spelt `instance_id` or `id`) and `answer` are required, the rest optional. Each
answer is judged as an answer of a run made here is (the task's canonical reading, strict and paper
scoring). A bad line is reported with its number and skipped; every other line is judged.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

from pydantic import AliasChoices, BaseModel, ConfigDict, Field, ValidationError

from csp.errors import UsageError
from csp.recorded.runs import RecordedRun, recorded_record
from csp.run.external import ReadingVerdict, RecordedOrigin
from csp.tasks.base import Instance, Scoring, Task
from csp.tasks.store import benchmark_id

SOURCE = "answers"
UNNAMED_MODEL = "unnamed"


class ExternalAnswer(BaseModel):
    """One line of an answers file."""

    model_config = ConfigDict(extra="ignore", populate_by_name=True)

    instance: str = Field(validation_alias=AliasChoices("instance", "instance_id", "id"))
    answer: str
    model: str | None = None
    label: bool | None = Field(default=None, description="the other harness's own verdict, if it gave one")
    prompt: str | None = None


class ScoreReport(BaseModel):
    """What scoring a file did."""

    lines: int = 0
    judged: int = 0
    kept: int = Field(default=0, description="already judged in the folder (a resumed scoring)")
    bad: list[str] = Field(default_factory=list, description="one message per bad line, naming its number")
    folders: list[Path] = Field(default_factory=list)


def _line_error(number: int, exc: Exception) -> str:
    if isinstance(exc, ValidationError):
        first = exc.errors()[0]
        where = ".".join(map(str, first["loc"])) or "line"
        return f"line {number}: {where}: {first['msg']}"
    return f"line {number}: not a JSON object ({str(exc).splitlines()[0]})"


def read_answers(path: Path) -> list[tuple[int, ExternalAnswer | str]]:
    """Each non-blank line's number with its answer, or the one-line reason it cannot be read."""
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"cannot read answers file {path}: {exc}") from None
    out: list[tuple[int, ExternalAnswer | str]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            data = json.loads(line)
            if not isinstance(data, dict):
                raise ValueError(f"a JSON {type(data).__name__}, not an object")
            out.append((number, ExternalAnswer.model_validate(data)))
        except (ValueError, ValidationError) as exc:
            out.append((number, _line_error(number, exc)))
    return out


def score_file(task: Task, instances: list[Instance], path: Path, out: Path,
               warn: Callable[[str], None]) -> ScoreReport:
    """Judge every readable line of `path` into `out/<model>/`; lines already judged there are kept."""
    by_name = {name: inst for inst in instances for name in inst.names()}
    benchmark = benchmark_id(task.name, instances)
    runs: dict[str, RecordedRun] = {}
    report = ScoreReport()
    for number, item in read_answers(path):
        report.lines += 1
        if isinstance(item, str):
            report.bad.append(item)
            warn(f"{path}: {item}")
            continue
        instance = by_name.get(item.instance)
        if instance is None:
            message = f"line {number}: no instance {item.instance!r} in {task.name} (ids like {instances[0].id})"
            report.bad.append(message)
            warn(f"{path}: {message}")
            continue
        model = item.model or UNNAMED_MODEL
        run = runs.get(model)
        if run is None:
            run = runs[model] = RecordedRun(out / model)
            report.folders.append(out / model)
        strict = task.check(instance, item.answer, Scoring.STRICT)
        paper = task.check(instance, item.answer, Scoring.PAPER)
        origin = RecordedOrigin(source=SOURCE, file=path.name, prompt=item.prompt or path.stem, line=number,
                                external_label=item.label, external_judge="the answers file's label",
                                readings=[ReadingVerdict(reading="raw", verdict=strict)])
        if run.add(recorded_record(instance, origin, model, benchmark, strict=strict, paper=paper)):
            report.judged += 1
        else:
            report.kept += 1
    return report
