"""A task's instances as flat records for other harnesses: prompts in one file, references in another.

The references go to their own file so a harness can hand the instance file to a model's side and keep the
reference file with its scorer only.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, Field

from csp.tasks.base import Instance, Task
from csp.tasks.store import benchmark_id

ExportFormat = Literal["jsonl", "parquet"]
FORMATS: tuple[ExportFormat, ...] = ("jsonl", "parquet")


class ExportedInstance(BaseModel):
    """One instance as another harness reads it: the prompt every method gets, and the problem without its reference."""

    id: str
    task: str
    split: str
    tier: int
    benchmark_version: int | None
    instances_hash: str | None
    prompt: str
    problem: dict[str, Any] = Field(description="the instance's own fields (no id, tier, seed or reference)")


class ExportedReference(BaseModel):
    """One instance's stored reference: the plan, its cost and how good it is proven to be."""

    id: str
    task: str
    split: str
    answer: str
    cost: float
    lower_bound: float
    proven: bool
    bound_method: str
    solver: str


class ExportedFiles(BaseModel):
    """What an export wrote."""

    instances: Path
    references: Path
    count: int
    with_reference: int


def exported_instance(task: Task, instance: Instance, split: str, version: int | None, digest: str | None) -> ExportedInstance:
    """The record of one instance (its prompt built by the task, as every method gets it)."""
    problem = instance.model_dump(mode="json", exclude={"task", "id", "tier", "seed", "reference"})
    return ExportedInstance(id=instance.id, task=task.name, split=split, tier=instance.tier, benchmark_version=version,
                            instances_hash=digest, prompt=task.prompt(instance), problem=problem)


def exported_reference(instance: Instance, split: str) -> ExportedReference | None:
    """The record of an instance's reference; None when it has none stored."""
    ref = instance.reference
    if ref is None:
        return None
    return ExportedReference(id=instance.id, task=instance.task, split=split, answer=ref.answer, cost=ref.cost,
                             lower_bound=ref.lower_bound, proven=ref.proven, bound_method=ref.bound_method,
                             solver=ref.solver)


def export_instances(task: Task, instances: list[Instance], split: str, out_dir: Path,
                     fmt: ExportFormat = "jsonl") -> ExportedFiles:
    """Write `<task>.<split>.<fmt>` and `<task>.<split>.references.<fmt>` into `out_dir`."""
    ident = benchmark_id(task.name, instances)
    records = [exported_instance(task, inst, split, ident.version, ident.instances_hash) for inst in instances]
    references = [r for r in (exported_reference(inst, split) for inst in instances) if r is not None]
    out_dir.mkdir(parents=True, exist_ok=True)
    stem = f"{task.name}.{split}"
    paths = ExportedFiles(instances=out_dir / f"{stem}.{fmt}", references=out_dir / f"{stem}.references.{fmt}",
                          count=len(records), with_reference=len(references))
    write = _write_parquet if fmt == "parquet" else _write_jsonl
    write(paths.instances, [r.model_dump(mode="json") for r in records])
    write(paths.references, [r.model_dump(mode="json") for r in references])
    return paths


def _write_jsonl(path: Path, rows: list[dict[str, Any]]) -> None:
    path.write_text("".join(json.dumps(row, sort_keys=True) + "\n" for row in rows))


def _write_parquet(path: Path, rows: list[dict[str, Any]]) -> None:
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError as exc:
        raise ImportError("parquet export needs pyarrow: pip install 'csp[export]'") from exc
    # Each task's problem has its own shape; one JSON text column keeps every task's file one flat schema.
    flat = [{k: json.dumps(v, sort_keys=True) if isinstance(v, dict) else v for k, v in row.items()} for row in rows]
    pq.write_table(pa.Table.from_pylist(flat), path)
