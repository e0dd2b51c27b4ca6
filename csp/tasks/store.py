"""Reading task specs and frozen instances from `tasks/`, and regenerating them deterministically."""

from __future__ import annotations

import hashlib
import logging
import os
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from csp.tasks.base import Instance, RejectedInstance, Task, TaskSpec, get_task, validate_spec

log = logging.getLogger(__name__)

InstanceT = TypeVar("InstanceT", bound=Instance)

# libyaml's loader reads the frozen instances several times faster than the pure-Python one.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class SpecError(ValueError):
    """A task spec or instance file that cannot be read; the message is one line for the user."""


def tasks_root() -> Path:
    """The `tasks/` folder: `$CSP_TASKS_DIR`, else the one beside the package."""
    env = os.environ.get("CSP_TASKS_DIR")
    return Path(env) if env else Path(__file__).resolve().parents[2] / "tasks"


def spec_path(task: str) -> Path:
    return tasks_root() / f"{task}.yaml"


def instances_dir(task: str, split: str = "test") -> Path:
    sub = "instances" if split == "test" else split
    return tasks_root() / task / sub


def load_spec(task: str, path: Path | None = None) -> TaskSpec:
    """Parse and validate `tasks/<task>.yaml`."""
    path = path or spec_path(task)
    try:
        data = yaml.safe_load(path.read_text())
    except FileNotFoundError as exc:
        raise SpecError(f"task spec not found: {path}") from exc
    except yaml.YAMLError as exc:
        raise SpecError(f"malformed task spec {path}: {str(exc).splitlines()[0]}") from exc
    if not isinstance(data, dict):
        raise SpecError(f"malformed task spec {path}: expected a mapping at the top level")
    try:
        return validate_spec(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        # A tier or limit the task's own models reject arrives as a ValueError that already names
        # the task, tier and field; a field of the spec itself is named by its location.
        where = ".".join(map(str, first["loc"]))
        message = str(first["ctx"]["error"]) if not where and "error" in first.get("ctx", {}) else first["msg"]
        raise SpecError(f"malformed task spec {path}: {f'{where}: ' if where else ''}{message}") from exc


def dump_yaml(data: dict[str, Any]) -> str:
    """Deterministic YAML for instance files (key order kept, so regeneration is byte-identical)."""
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100, allow_unicode=True)


def instance_to_yaml(instance: Instance) -> str:
    return dump_yaml(instance.model_dump(mode="json", exclude_none=False))


def read_instance(task: Task, path: Path) -> Instance:
    """Load one instance file, with a one-line error for unreadable files."""
    try:
        data = yaml.load(Path(path).read_text(), Loader=_LOADER)
        return task.load_instance(data)
    except FileNotFoundError as exc:
        raise SpecError(f"instance file not found: {path}") from exc
    except ValidationError as exc:  # pydantic's first line names the model, not the field: name the field
        first = exc.errors()[0]
        where = ".".join(map(str, first["loc"]))
        raise SpecError(f"unreadable instance {path}: {f'{where}: ' if where else ''}{first['msg']}") from exc
    except (yaml.YAMLError, TypeError) as exc:
        raise SpecError(f"unreadable instance {path}: {str(exc).splitlines()[0]}") from exc


def write_instance(instance: Instance, directory: Path) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{instance.id}.yaml"
    path.write_text(instance_to_yaml(instance))
    return path


def load_instances(task_name: str, split: str = "test", per_tier: int | None = None) -> list[Instance]:
    """The instances of a task split in id order (tier, then index): frozen ones from disk, and
    train/dev generated from their own seeds (`per_tier` of each tier, default the spec's)."""
    task = get_task(task_name)
    directory = instances_dir(task_name, split)
    if not directory.is_dir():
        if split == "published":
            raise SpecError(
                f"no published instances for {task_name}; import them with "
                f"`python -m csp.tasks import-published PATH/TO/dataset_gather`"
            )
        if split != "test":
            spec = load_spec(task_name)
            if split not in spec.splits:
                raise SpecError(f"task {task_name!r} has no split {split!r}; choose one of: "
                                f"{', '.join(['test', *spec.splits, 'published'])} (published after importing it)")
            return list(generate_instances(task, spec, split, per_tier=per_tier))
        raise SpecError(f"no instances for task {task_name!r} in {directory}; run `python -m csp.tasks generate {task_name}`")
    instances = [read_instance(task, p) for p in sorted(directory.glob("*.yaml"))]
    return sorted(instances, key=lambda inst: (inst.tier, inst.id))


def training_problems(task_name: str, count: int = 2) -> list[Instance]:
    """The first `count` problems of the task's train split, one per tier from the smallest (generalized planning's)."""
    return load_instances(task_name, "train", per_tier=1)[:count]


def instances_of(model: type[InstanceT], task_name: str, split: str = "test") -> list[InstanceT]:
    """`load_instances` as the task's own instance model (for code that reads the family's fields)."""
    return [_as(model, inst) for inst in load_instances(task_name, split)]


def find_instance_of(model: type[InstanceT], task_name: str, ref: str, split: str = "test") -> InstanceT:
    """`find_instance` as the task's own instance model."""
    return _as(model, find_instance(task_name, ref, split))


def _as(model: type[InstanceT], instance: Instance) -> InstanceT:
    """`instance` as `model` (TypeError when it was stored as another task's model)."""
    if not isinstance(instance, model):
        raise TypeError(f"instance {instance.id} of {instance.task} is a {type(instance).__name__}, not {model.__name__}")
    return instance


def find_instance(task_name: str, ref: str, split: str = "test") -> Instance:
    """An instance by YAML path or by id."""
    task = get_task(task_name)
    path = Path(ref)
    if path.suffix in {".yaml", ".yml"} or path.exists():
        return read_instance(task, path)
    for candidate in (instances_dir(task_name, split) / f"{ref}.yaml",):
        if candidate.exists():
            return read_instance(task, candidate)
    named = [inst for inst in load_instances(task_name, split) if ref in inst.names()]  # an imported file's name
    if named:
        return named[0]
    raise SpecError(f"no instance {ref!r} for task {task_name!r} (give an id such as t1_00 or a YAML path)")


def instances_hash(instances: Iterable[Instance]) -> str:
    """A short hash of an instance set (problems and stored references), independent of its order."""
    digest = hashlib.sha256()
    for inst in sorted(instances, key=lambda i: i.id):
        digest.update(inst.model_dump_json().encode())
        digest.update(b"\n")
    return digest.hexdigest()[:16]


class BenchmarkId(BaseModel):
    """Which benchmark a result belongs to: the task, its spec's version and a hash of the instance set."""

    model_config = ConfigDict(frozen=True)

    task: str
    version: int | None  # None: a result written before benchmarks were versioned
    instances_hash: str | None

    def describe(self) -> str:
        """The benchmark in words, for messages about mixed or mismatched results."""
        if self.version is None:
            return f"{self.task} benchmark of unknown version (written before versioning)"
        return f"{self.task} benchmark version {self.version} (instances {self.instances_hash})"


def benchmark_id(task_name: str, instances: Iterable[Instance]) -> BenchmarkId:
    """The benchmark identity of a task's instance set: its spec's version and the set's hash."""
    return BenchmarkId(task=task_name, version=load_spec(task_name).version, instances_hash=instances_hash(instances))


def instance_id(tier: int, index: int, split: str = "test") -> str:
    prefix = "" if split == "test" else f"{split}_"
    return f"{prefix}t{tier}_{index:02d}"


def frozen_content_keys(task: Task, spec: TaskSpec) -> set[str]:
    """Content keys of the test split: from the frozen files when present, else regenerated."""
    directory = instances_dir(task.name, "test")
    if directory.is_dir() and any(directory.glob("*.yaml")):
        return {read_instance(task, p).content_key() for p in directory.glob("*.yaml")}
    return {inst.content_key() for inst in generate_instances(task, spec, "test")}


def frozen_symmetry_keys(task: Task, spec: TaskSpec) -> set[str]:
    """Symmetry keys of the test split: from the frozen files when present, else regenerated."""
    directory = instances_dir(task.name, "test")
    if directory.is_dir() and any(directory.glob("*.yaml")):
        return {task.symmetry_key(read_instance(task, p)) for p in directory.glob("*.yaml")}
    return {task.symmetry_key(inst) for inst in generate_instances(task, spec, "test")}


def generate_instances(task: Task, spec: TaskSpec, split: str = "test", per_tier: int | None = None) -> Iterator[Instance]:
    """Every instance of a split: per tier, seeds counted up from the split seed, rejecting
    draws the generator refuses and draws equal to an earlier one up to renaming of colours, agents
    or blocks (`Task.symmetry_key`; also across splits: train and dev never repeat a test instance,
    and dev never repeats a train instance). A train or dev tier whose distinct problems run out
    (BoxNet's 1 x 2 grid has 20 up to renaming colours, all in the test split) ends early."""
    split_spec = spec.split(split)
    seen: set[str] = set()
    if split != "test":
        seen |= frozen_symmetry_keys(task, spec)
    if split == "dev" and "train" in spec.splits:
        seen |= {task.symmetry_key(inst) for inst in generate_instances(task, spec, "train")}
    count = split_spec.per_tier if per_tier is None else min(per_tier, split_spec.per_tier)
    for tier in range(1, len(spec.tiers) + 1):
        seed = split_spec.seed + tier * 100_000
        for index in range(count):
            found = False
            for _attempt in range(spec.max_attempts_per_instance):
                seed += 1
                try:
                    inst = task.generate(spec, tier, seed, instance_id(tier, index, split))
                except RejectedInstance:
                    continue
                key = task.symmetry_key(inst)
                if key in seen:
                    continue
                seen.add(key)
                found = True
                yield inst
                break
            if found:
                continue
            if split == "test":
                raise SpecError(
                    f"{task.name} tier {tier}: no acceptable instance after {spec.max_attempts_per_instance} draws"
                )
            log.warning("%s %s tier %d: no new distinct instance after %d draws; the tier has %d",
                        task.name, split, tier, spec.max_attempts_per_instance, index)
            break
