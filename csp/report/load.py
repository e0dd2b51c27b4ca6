"""Finding run folders under the paths given and reading their results, config and transcripts."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, ValidationError

from csp.run.results import RESULTS_FILE, BenchmarkId, ResultRecord, ResultsFile
from csp.run.transcript import InstanceTranscript

log = logging.getLogger(__name__)


class ReportError(Exception):
    """A problem with the report's inputs; shown to the user in one line."""


class Run(BaseModel):
    """One run folder: its records and the parts of its resolved config a report groups by."""

    model_config = ConfigDict(arbitrary_types_allowed=True)

    path: Path
    name: str
    config: dict[str, Any]
    records: list[ResultRecord]

    @property
    def max_rounds(self) -> int | None:
        value = (self.config.get("method") or {}).get("max_rounds")
        return int(value) if isinstance(value, int | float) else None

    def transcript(self, instance_id: str) -> InstanceTranscript | None:
        """The instance's transcript, or None when it is missing or unreadable (a page says there is none)."""
        path = self.path / "transcripts" / f"{instance_id}.json"
        try:
            return InstanceTranscript.model_validate_json(path.read_bytes())
        except FileNotFoundError:
            return None
        except (OSError, ValidationError) as exc:
            log.warning("unreadable transcript %s: %s", path, str(exc).splitlines()[0])
            return None


def find_run_folders(paths: list[Path]) -> list[Path]:
    """Every folder holding a results file at or below the given paths, each once, in sorted order."""
    found: list[Path] = []
    for path in paths:
        if not path.exists():
            raise ReportError(f"no such path: {path}")
        if (path / RESULTS_FILE).is_file():
            found.append(path)
        elif path.is_dir():
            found.extend(p.parent for p in sorted(path.rglob(RESULTS_FILE)))
        else:
            raise ReportError(f"not a run folder or a folder of runs: {path}")
    unique = sorted({p.resolve() for p in found})
    if not unique:
        raise ReportError(f"no run folders (with {RESULTS_FILE}) under: {', '.join(map(str, paths))}")
    return unique


def read_config(folder: Path) -> dict[str, Any]:
    """The run's resolved config from `.hydra/config.yaml` ({} when absent or unreadable)."""
    from omegaconf import OmegaConf

    path = folder / ".hydra" / "config.yaml"
    if not path.is_file():
        return {}
    try:
        cfg = OmegaConf.load(path)
        try:
            data = OmegaConf.to_container(cfg, resolve=True)
        except Exception:  # interpolations that need Hydra's runtime (e.g. ${now:...}) stay unresolved
            data = OmegaConf.to_container(cfg, resolve=False)
    except Exception as exc:
        raise ReportError(f"unreadable config {path}: {str(exc).splitlines()[0]}") from None
    return {str(key): value for key, value in data.items()} if isinstance(data, dict) else {}


def load_runs(paths: list[Path]) -> list[Run]:
    """Every run under `paths`, named uniquely by folder name (parent prepended on clashes)."""
    folders = find_run_folders(paths)
    runs: list[Run] = []
    names: set[str] = set()
    for folder in folders:
        results = ResultsFile(folder / RESULTS_FILE)
        records = results.read()
        warning = results.unreadable_warning()
        if warning:
            log.warning(warning)
        name = folder.name
        if name in names:
            name = f"{folder.parent.name}_{folder.name}"
        suffix = 2
        base = name
        while name in names:
            name, suffix = f"{base}_{suffix}", suffix + 1
        names.add(name)
        config = read_config(folder)
        runs.append(Run(path=folder, name=name, config=config, records=complete_labels(records, config)))
    if not any(run.records for run in runs):
        raise ReportError("the run folders hold no finished instances yet")
    check_one_benchmark(runs)
    return runs


def complete_labels(records: list[ResultRecord], config: dict[str, Any]) -> list[ResultRecord]:
    """Fill the labels older results files lack (roles, method label) from the run's config.

    Before each line recorded its roles, only the main model's oracle flag was kept; the roles come
    from the config's `model.task/check/steer`, so such a run with an oracle role is an oracle run
    here too. The method label is derived from the config's method settings as a new run derives it.
    """
    from csp.provenance import ProgramError, read_program, roles_from_config
    from csp.run.labels import method_label

    method: dict[str, Any] | None = config["method"] if isinstance(config.get("method"), dict) else None
    model: dict[str, Any] = config["model"] if isinstance(config.get("model"), dict) else {}
    tag = None
    if method and method.get("program"):
        try:
            tag = read_program(str(method["program"]))[0].tag
        except ProgramError:
            tag = f"unknown@{Path(str(method['program'])).parent.name or method['program']}"
    derived = method_label(method, program_tag=tag) if method else None
    completed = []
    for record in records:
        update: dict[str, Any] = {}
        if not record.roles:
            update["roles"] = roles_from_config({"id": record.model, **model}, main_is_oracle=record.is_oracle)
        if record.method_label is None:
            update["method_label"] = derived or record.method
        roles = update.get("roles", record.roles)
        if not record.is_oracle and any(m.oracle for m in roles.values()):
            update["is_oracle"] = True
        completed.append(record.model_copy(update=update) if update else record)
    return completed


def check_one_benchmark(runs: list[Run]) -> None:
    """Refuse to report results of one task and split that come from different benchmark versions."""
    seen: dict[tuple[str, str], tuple[BenchmarkId, Run]] = {}
    for run in runs:
        for record in run.records:
            key, bench = (record.task, record.split), record.benchmark()
            first = seen.setdefault(key, (bench, run))
            if first[0] != bench:
                raise ReportError(f"{first[1].path} holds results of the {first[0].describe()} but {run.path} of the "
                                  f"{bench.describe()}; report each benchmark version separately")
