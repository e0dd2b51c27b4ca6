"""csp's instances as inspect Samples, and the way back from a sample to its task and instance.

A sample carries the prompt every csp method gets, the instance's id and tier, and the benchmark's identity;
never its reference, which the scorer reads from csp's instance store in the harness.
"""

from __future__ import annotations

import functools
from typing import Any

from inspect_ai.dataset import Sample
from pydantic import BaseModel

from csp.tasks.base import Instance, Task, get_task
from csp.tasks.store import BenchmarkId, benchmark_id, load_instances


class SampleOrigin(BaseModel):
    """What a sample's metadata says of where it comes from."""

    task: str
    split: str
    tier: int
    instance_id: str
    benchmark_version: int | None
    instances_hash: str | None


def to_sample(task: Task, instance: Instance, split: str, ident: BenchmarkId) -> Sample:
    """One instance as a Sample: the prompt as input, the instance id as id, no target (the scorer knows it)."""
    origin = SampleOrigin(task=task.name, split=split, tier=instance.tier, instance_id=instance.id,
                          benchmark_version=ident.version, instances_hash=ident.instances_hash)
    return Sample(input=task.prompt(instance), id=instance.id, metadata=origin.model_dump())


def origin_of(metadata: dict[str, Any]) -> SampleOrigin:
    """The origin a csp sample's metadata records (a ValueError for a sample csp did not make)."""
    try:
        return SampleOrigin.model_validate(metadata)
    except Exception as exc:
        raise ValueError("not a csp sample: its metadata names no csp task and instance") from exc


@functools.lru_cache(maxsize=64)
def _instances(task_name: str, split: str) -> dict[str, Instance]:
    return {inst.id: inst for inst in load_instances(task_name, split)}


def resolve(origin: SampleOrigin) -> tuple[Task, Instance]:
    """The task and stored instance (reference included) a sample stands for, read in the harness."""
    return get_task(origin.task), _instances(origin.task, origin.split)[origin.instance_id]


def samples_of(task: Task, instances: list[Instance], split: str) -> list[Sample]:
    """Every instance as a Sample, tagged with the benchmark identity of the whole split."""
    ident = benchmark_id(task.name, load_instances(task.name, split))
    return [to_sample(task, inst, split, ident) for inst in instances]
