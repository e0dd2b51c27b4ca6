"""Freezing an instance set: attach references (kept from the files on disk or solved once) and write the files."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from csp.tasks import store
from csp.tasks.base import Instance, Reference, Scoring, Task

Progress = Callable[[list[Instance], str], Iterable[Instance]]


class FreezeReport(BaseModel):
    """What freezing one instance set did."""

    written: list[Instance] = []
    solved: int = 0
    kept: int = 0
    stale_removed: int = 0
    errors: list[str] = []

    @property
    def proven(self) -> int:
        """How many written references are proven optimal."""
        return sum(1 for inst in self.written if inst.reference is not None and inst.reference.proven)


def better(new: Reference, old: Reference) -> bool:
    """Whether a fresh reference improves on a stored one: a proof, a cheaper plan or a tighter bound."""
    if new.proven != old.proven:
        return new.proven
    return (new.cost, -new.lower_bound) < (old.cost, -old.lower_bound)


def problem_fields(instance: Instance) -> dict[str, Any]:
    """The stored fields of an instance without its reference (what a regeneration may change)."""
    return instance.model_dump(mode="json", exclude={"reference"})


def read_frozen(task: Task, directory: Path) -> dict[str, Instance]:
    """The instances already frozen in `directory`, by id (an unreadable file counts as absent)."""
    frozen: dict[str, Instance] = {}
    for path in sorted(directory.glob("*.yaml")) if directory.is_dir() else []:
        try:
            frozen[path.stem] = store.read_instance(task, path)
        except store.SpecError:
            continue
    return frozen


def fresh_reference(task: Task, instance: Instance, budget_s: float | None) -> Reference | str:
    """A reference from the task's solver, or a one-line reason there is none."""
    try:
        ref = task.solve(instance, budget_s=budget_s)
    except Exception as exc:  # an instance the solver cannot handle is reported, not fatal
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
        return f"no reference ({type(exc).__name__}: {first})"
    for scoring in Scoring:  # a solver bug: never store a reference the validator rejects
        verdict = task.check(instance, ref.answer, scoring)
        if not verdict.valid:
            return f"the reference plan fails under {scoring.value} scoring: {verdict.code}: {verdict.message}"
    return ref


def freeze(task: Task, instances: Iterable[Instance], directory: Path, *, budget_s: float | None = None,
           refresh_unproven: bool = False, progress: Progress | None = None) -> FreezeReport:
    """Write `instances` into `directory`, each with its reference, and remove files of instances not among them.

    A reference belongs to the problem alone, so the stored one of an unchanged problem is kept (same
    id and fields, else the same content under another id): freezing twice writes identical files even
    though an unproven solve depends on the budget and the machine's speed. Other instances are solved
    once with `budget_s`; `refresh_unproven` also re-solves kept unproven references and keeps the better.
    An instance without any reference is not written; the report says why.
    """
    items = list(instances)
    frozen = read_frozen(task, directory)
    by_content = {i.content_key(): i.reference for i in frozen.values() if i.reference is not None}
    report = FreezeReport()
    for inst in (progress or (lambda listed, _desc: listed))(items, f"freeze {task.name}"):
        previous = frozen.get(inst.id)
        same = previous is not None and problem_fields(previous) == problem_fields(inst)
        kept = previous.reference if same and previous is not None else None
        kept = kept or by_content.get(inst.content_key())
        chosen = kept if kept is not None and (kept.proven or not refresh_unproven) else None
        if chosen is None:
            fresh = fresh_reference(task, inst, budget_s)
            if isinstance(fresh, str):
                report.errors.append(f"{inst.id}: {fresh}")
            elif kept is None or better(fresh, kept):
                chosen = fresh
                report.solved += 1
        if chosen is None and kept is not None:
            chosen = kept
        if chosen is None:
            continue
        report.kept += chosen is kept
        written = inst.model_copy(update={"reference": chosen})
        store.write_instance(written, directory)
        report.written.append(written)
    for stale in sorted(set(frozen) - {i.id for i in report.written}):
        (directory / f"{stale}.yaml").unlink()
        report.stale_removed += 1
    return report
