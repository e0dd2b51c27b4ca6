"""The import driver: read every published format, drop duplicates, solve references, write instance files."""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Iterable
from pathlib import Path
from types import ModuleType
from typing import Any

from pydantic import BaseModel

from csp.published.common import Found
from csp.tasks import store
from csp.tasks.base import Instance, Reference, Scoring, Task, get_task
from csp.tasks.blocksworld import published as blocksworld
from csp.tasks.boxlift import published as boxlift
from csp.tasks.boxnet import published as boxnet
from csp.tasks.boxnet_v2 import published as boxnet_v2
from csp.tasks.gridworld import published as gridworld

SPLIT = "published"
DEFAULT_BUDGET_S = 0.2  # per instance; unproven references keep their lower bound
FORMATS: dict[str, ModuleType] = {m.TASK: m for m in (blocksworld, boxlift, boxnet, boxnet_v2, gridworld)}

Progress = Callable[[list[Found], str], Iterable[Found]]


class TaskImport(BaseModel):
    """What importing one task's published files did."""

    task: str
    folder: str
    written: int = 0
    solved: int = 0
    kept: int = 0
    proven: int = 0
    stale_removed: int = 0
    per_tier: dict[int, int] = {}
    empty_tiers: list[int] = []
    duplicates: list[str] = []
    errors: list[str] = []
    notes: list[str] = []
    seconds: float = 0.0

    def summary(self) -> str:
        tiers = " ".join(f"t{t}:{n}" for t, n in sorted(self.per_tier.items()))
        line = (f"{self.task}: {self.written} instances ({tiers}); {len(self.duplicates)} duplicates dropped, "
                f"{len(self.errors)} unreadable; {self.proven} proven optimal; {self.solved} solved now, "
                f"{self.kept} references kept; {self.seconds:.1f} s")
        if self.empty_tiers:
            line += f"; no published instances for tier {', '.join(map(str, self.empty_tiers))}"
        return line


def better(new: Reference, old: Reference) -> bool:
    """Whether a fresh reference improves on a stored one: a proof, a cheaper plan or a tighter bound."""
    if new.proven != old.proven:
        return new.proven
    return (new.cost, -new.lower_bound) < (old.cost, -old.lower_bound)


def _plan_fields(instance: Instance) -> dict[str, Any]:
    return instance.model_dump(mode="json", exclude={"reference"})


def _stored(task: Task, directory: Path) -> dict[str, Instance]:
    """Instances already in the output folder, by id (unreadable files are treated as absent)."""
    stored: dict[str, Instance] = {}
    for path in sorted(directory.glob("*.yaml")) if directory.is_dir() else []:
        try:
            stored[path.stem] = store.read_instance(task, path)
        except store.SpecError:
            continue
    return stored


def _fresh_reference(task: Task, inst: Instance, budget_s: float | None) -> Reference | str:
    """A reference from the task's solver, or a one-line reason there is none."""
    try:
        ref = task.solve(inst, budget_s=budget_s)
    except Exception as exc:  # a published instance our solver cannot handle is reported, not fatal
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
        return f"no reference ({type(exc).__name__}: {first})"
    for scoring in Scoring:  # a solver bug: never store a reference the validator rejects
        verdict = task.check(inst, ref.answer, scoring)
        if not verdict.valid:
            return f"the reference plan fails under {scoring.value} scoring: {verdict.code}: {verdict.message}"
    return ref


def distinct(found: list[Found]) -> tuple[list[Found], list[str]]:
    """The instances with duplicates (equal content keys) dropped, and a line per dropped one."""
    first: dict[str, Found] = {}
    dropped = []
    for item in found:
        key = item.instance.content_key()
        if key in first:
            dropped.append(f"{item.instance.id} ({item.source}) duplicates {first[key].instance.id} ({first[key].source})")
        else:
            first[key] = item
    return list(first.values()), dropped


def import_task(task_name: str, root: Path, out_dir: Path, budget_s: float | None = DEFAULT_BUDGET_S,
                progress: Progress | None = None, refresh_unproven: bool = False) -> TaskImport:
    """Import one task's published folder under `root` into `out_dir`; see `import_published`."""
    began = time.perf_counter()
    fmt = FORMATS[task_name]
    task = get_task(task_name)
    report = TaskImport(task=task_name, folder=fmt.FOLDER)
    spec = store.load_spec(task_name)
    reading = fmt.read(root, spec)
    report.errors += reading.errors
    report.notes += reading.notes
    kept_items, report.duplicates = distinct(reading.found)
    stored = _stored(task, out_dir)
    known = {i.content_key(): i.reference for i in stored.values() if i.reference is not None}
    written: list[Instance] = []
    for item in (progress or (lambda items, _desc: items))(kept_items, f"import {task_name}"):
        inst = item.instance
        previous = stored.get(inst.id)
        # A reference belongs to the problem alone; reusing it makes a second import byte-identical
        # even though an unproven solve depends on the budget and the machine's speed.
        if previous is not None and previous.reference is not None and _plan_fields(previous) == _plan_fields(inst):
            kept = previous.reference
        else:
            kept = known.get(inst.content_key())
        if kept is not None and (kept.proven or not refresh_unproven):
            inst.reference = kept
            report.kept += 1
        else:
            fresh = _fresh_reference(task, inst, budget_s)
            if isinstance(fresh, str):
                report.errors.append(f"{item.source}: {fresh}")
            if isinstance(fresh, Reference) and (kept is None or better(fresh, kept)):
                inst.reference = fresh
                report.solved += 1
            elif kept is not None:
                inst.reference = kept
                report.kept += 1
            else:
                continue
        store.write_instance(inst, out_dir)
        written.append(inst)
    ids = {i.id for i in written}
    for stale in sorted(set(stored) - ids):
        (out_dir / f"{stale}.yaml").unlink()
        report.stale_removed += 1
    report.written = len(written)
    report.proven = sum(1 for i in written if i.reference and i.reference.proven)
    report.per_tier = dict(sorted(Counter(i.tier for i in written).items()))
    report.empty_tiers = [t for t in range(1, len(spec.tiers) + 1) if t not in report.per_tier]
    report.seconds = round(time.perf_counter() - began, 3)
    return report


def import_published(root: Path, out_root: Path | None = None, tasks: list[str] | None = None,
                     budget_s: float | None = DEFAULT_BUDGET_S, progress: Progress | None = None,
                     refresh_unproven: bool = False) -> list[TaskImport]:
    """Import the published data set at `root` (the `dataset_gather` folder) as the `published` split.

    Writes `<out_root>/<task>/published/<id>.yaml` (default out_root: the tasks folder) for every task
    in `tasks` (default: every task whose folder exists under `root`); raises ValueError with a
    one-line message when `root` holds none of the asked folders or a task has no published format.
    Stored references of unchanged instances are kept (so importing twice gives identical files);
    `refresh_unproven` re-solves the unproven ones and keeps whichever reference is better.
    """
    root = Path(root)
    if not root.is_dir():
        raise ValueError(f"published data folder not found: {root}")
    unknown = [t for t in tasks or [] if t not in FORMATS]
    if unknown:
        raise ValueError(f"no published format for {', '.join(unknown)}; known: {', '.join(FORMATS)}")
    chosen = list(tasks) if tasks else [t for t, m in FORMATS.items() if (root / m.FOLDER).is_dir()]
    missing = [f"{FORMATS[t].FOLDER}" for t in chosen if not (root / FORMATS[t].FOLDER).is_dir()]
    if missing or not chosen:
        what = ", ".join(missing) if missing else ", ".join(m.FOLDER for m in FORMATS.values())
        raise ValueError(f"{root} has no {what} (give the dataset_gather folder of the paper's data)")
    base = Path(out_root) if out_root is not None else store.tasks_root()
    return [import_task(t, root, base / t / SPLIT, budget_s, progress, refresh_unproven) for t in chosen]
