"""A run's identity: what must not change between a run and its resumption in the same folder."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from csp import sandbox
from csp.provenance import ProgramError, read_program
from csp.run.results import RESULTS_FILE, ResultsFile, write_json_atomic
from csp.run.settings import RunSettings
from csp.tasks.store import BenchmarkId

# Model settings that change how calls are made, not what a run measures: a resumed run may differ.
_TRANSPORT = {"api_base", "api_key_env", "timeout_s", "num_retries", "cache"}


def run_identity(settings: RunSettings) -> dict[str, Any]:
    """What must not change between a run and its resumption: task, model, method, split and seed.

    A dict because it is stored as `run.json` and compared key by key with the one stored before.
    """
    data = settings.model_dump(mode="json", include={"task", "model", "method", "split", "seed", "roles"})
    if settings.variant != "plain":
        data["variant"] = settings.variant  # plain runs keep the identity they had before variants existed
    for model in [data["model"], *data["roles"].values()]:
        for key in _TRANSPORT:
            model.pop(key, None)
        # Defaults of settings added later are left out, so folders written before they existed resume.
        if model.get("on_truncation") == "record":
            model.pop("on_truncation")
        if model.get("prompt_cache") is True:
            model.pop("prompt_cache")
    if data["method"].get("history") == "latest":
        data["method"].pop("history")  # the only layout before the setting existed: such folders resume with it
    if settings.method.program:
        # The same path may hold another program by now: the content is what the results depend on.
        try:
            data["program_sha256"] = read_program(settings.method.program)[0].sha256
        except ProgramError:
            pass  # reported when the program is loaded
    return data


# What a user chose by name, in the order a refusal names them: the task, the method, the model, the split.
_NAMED_CHOICES = (("task", "name", "+task"), ("method", "name", "method"), ("model", "id", "model"))


def _named_difference(old: dict[str, Any], new: dict[str, Any]) -> str | None:
    """`method csp there, saycan now (resume with method=csp)`: a choice made by name that differs, or None."""
    for group, key, override in _NAMED_CHOICES:
        before, now = (old.get(group) or {}).get(key), (new.get(group) or {}).get(key)
        if before != now:
            return f"{group} {before} there, {now} now; resume it with {override}={before}"
    for key, default in (("split", "test"), ("variant", "plain"), ("seed", 0)):
        before, now = old.get(key, default), new.get(key, default)
        if before != now:
            return f"{key} {before} there, {now} now; resume it with {key}={before}"
    return None


def _first_difference(old: Any, new: Any, path: str = "") -> str:
    """The first key (dotted) at which two stored identities differ, with both values."""
    if isinstance(old, dict) and isinstance(new, dict):
        for key in sorted(set(old) | set(new)):
            if old.get(key) != new.get(key):
                return _first_difference(old.get(key), new.get(key), f"{path}.{key}" if path else key)
    return f"{path or 'settings'}: {old!r} there, {new!r} now"


def benchmark_mismatch(out_dir: Path, old: BenchmarkId, new: BenchmarkId) -> str:
    """The one-line refusal to resume a folder holding results of another benchmark version."""
    return (f"{out_dir} holds results of the {old.describe()}, this run is the {new.describe()}; "
            "results of different benchmark versions are never mixed: choose another hydra.run.dir")


def check_same_run(out_dir: Path, settings: RunSettings, benchmark: BenchmarkId | None = None) -> None:
    """Refuse to resume a folder whose results came from other settings or another benchmark version
    (they would be mixed up)."""
    path = out_dir / "run.json"
    identity = run_identity(settings)
    # Every program of a folder ran under one isolation: a resumed run must get the same (labels are the truth).
    identity["isolation"] = sandbox.isolation_label()
    if benchmark is not None:
        identity["benchmark"] = benchmark.model_dump(mode="json")
        # The results lines are the truth: a folder without run.json may still hold older results.
        for record in ResultsFile(out_dir / RESULTS_FILE).read():
            if record.benchmark() != benchmark:
                raise ValueError(benchmark_mismatch(out_dir, record.benchmark(), benchmark))
    if path.exists():
        old = json.loads(path.read_text())
        if benchmark is not None and old.get("benchmark") != identity["benchmark"]:
            before = BenchmarkId.model_validate(old["benchmark"]) if isinstance(old.get("benchmark"), dict) \
                else BenchmarkId(task=benchmark.task, version=None, instances_hash=None)
            raise ValueError(benchmark_mismatch(out_dir, before, benchmark))
        if "isolation" not in old:
            identity.pop("isolation")  # a folder written before the isolation was recorded
        if old != identity:
            named = _named_difference(old, identity)
            if named is not None:
                raise ValueError(f"{out_dir} holds results of another run ({named}), or choose another hydra.run.dir")
            raise ValueError(f"{out_dir} holds results of another run ({_first_difference(old, identity)}); "
                             "choose another hydra.run.dir")
    else:
        write_json_atomic(path, identity)
