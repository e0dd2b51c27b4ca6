"""The import driver: read every published format, drop duplicates, solve references, write instance files."""

from __future__ import annotations

import functools
import time
from collections import Counter
from pathlib import Path

from pydantic import BaseModel

from csp.published.common import Found, Reading
from csp.tasks import store
from csp.tasks.base import get_task, task_names
from csp.tasks.freeze import Progress, freeze
from csp.tasks.offers import PublishedReader

SPLIT = "published"
DEFAULT_BUDGET_S = 0.2  # per instance; unproven references keep their lower bound


@functools.cache
def formats() -> dict[str, PublishedReader]:
    """Each family's reader of the paper's published data (`offers.published`), by task name."""
    return {name: load() for name in task_names() if (load := get_task(name).offers.published) is not None}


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
    fmt = formats()[task_name]
    task = get_task(task_name)
    report = TaskImport(task=task_name, folder=fmt.FOLDER)
    spec = store.load_spec(task_name)
    reading: Reading = fmt.read(root, spec)
    report.errors += reading.errors
    report.notes += reading.notes
    kept_items, report.duplicates = distinct(reading.found)
    source = {item.instance.id: item.source for item in kept_items}
    frozen = freeze(task, [item.instance for item in kept_items], out_dir, budget_s=budget_s,
                    refresh_unproven=refresh_unproven, progress=progress)
    # The freeze names an instance by id; the import report names the published file it came from.
    report.errors += [f"{source[line.split(': ', 1)[0]]}: {line.split(': ', 1)[1]}" for line in frozen.errors]
    report.solved, report.kept, report.stale_removed = frozen.solved, frozen.kept, frozen.stale_removed
    written = frozen.written
    report.written = len(written)
    report.proven = frozen.proven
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
    known = formats()
    unknown = [t for t in tasks or [] if t not in known]
    if unknown:
        raise ValueError(f"no published format for {', '.join(unknown)}; known: {', '.join(known)}")
    chosen = list(tasks) if tasks else [t for t, m in known.items() if (root / m.FOLDER).is_dir()]
    missing = [f"{known[t].FOLDER}" for t in chosen if not (root / known[t].FOLDER).is_dir()]
    if missing or not chosen:
        what = ", ".join(missing) if missing else ", ".join(m.FOLDER for m in known.values())
        raise ValueError(f"{root} has no {what} (give the dataset_gather folder of the paper's data)")
    base = Path(out_root) if out_root is not None else store.tasks_root()
    return [import_task(t, root, base / t / SPLIT, budget_s, progress, refresh_unproven) for t in chosen]
