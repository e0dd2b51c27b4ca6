"""Building a PDDL family from a user's files: spec, domain, instances with references, run config."""

from __future__ import annotations

import shutil
from collections.abc import Callable, Iterable
from pathlib import Path

from pydantic import BaseModel, Field

from csp.conf import conf_root
from csp.tasks.pddl.family import PddlInstance, domain_file
from csp.tasks.pddl.reader import PddlError, read_files
from csp.tasks.store import dump_yaml, instance_id, instances_dir, spec_path, tasks_root, write_instance

MAX_TIERS = 7


class ImportReport(BaseModel):
    """What an import did: problems imported, proven, and rejected with their reasons."""

    name: str
    imported: int = 0
    proven: int = 0
    tiers: int = 0
    rejected: list[str] = Field(default_factory=list)
    seconds: list[float] = Field(default_factory=list)

    def summary(self) -> str:
        """The one-line summary the command prints."""
        why = f" ({'; '.join(self.rejected[:3])}{' ...' if len(self.rejected) > 3 else ''})" if self.rejected else ""
        return (f"{self.name}: imported {self.imported} problems in {self.tiers} tiers by object count, "
                f"{self.proven} proven optimal, {self.imported - self.proven} unproven with a bound; "
                f"rejected {len(self.rejected)}{why}; run it with `python -m csp +task={self.name} model=...`")


def problem_files(paths: Iterable[str], domain: Path) -> list[Path]:
    """The problem files named, folders expanded to their `*.pddl` files (the domain file left out)."""
    out: list[Path] = []
    for raw in paths:
        path = Path(raw)
        if path.is_dir():
            out += sorted(p for p in path.glob("*.pddl") if p.resolve() != domain.resolve())
        elif path.is_file():
            out.append(path)
        else:
            raise PddlError(f"{path}: no such file or folder")
    if not out:
        raise PddlError("no problem files given (files, or folders holding *.pddl)")
    return out


def tiers_by_objects(counts: list[int], max_tiers: int = MAX_TIERS) -> list[int]:
    """The 1-based tier of each problem: distinct object counts in order, merged into at most
    `max_tiers` groups of about equal size."""
    distinct = sorted(set(counts))
    if len(distinct) <= max_tiers:
        rank = {c: k + 1 for k, c in enumerate(distinct)}
        return [rank[c] for c in counts]
    order = sorted(counts)
    cut = [order[min(len(order) - 1, (k * len(order)) // max_tiers)] for k in range(1, max_tiers)]
    return [1 + sum(c > edge for edge in cut) for c in counts]


def import_pddl(domain: Path, problems: list[str], name: str, budget_s: float, *, skip_bad: bool = False,
                progress: Callable[[list, str], Iterable] = lambda items, desc: items) -> ImportReport:
    """Read, check and solve every problem, then write the family (an existing one is replaced)."""
    from csp.tasks.pddl.family import PddlTask
    from csp.tasks.pddl.references import NoPlan, solve

    if not name.isidentifier():
        raise PddlError(f"--name {name!r} must be an identifier (letters, digits, underscores)")
    files = problem_files(problems, domain)
    report = ImportReport(name=name)
    domain_text = domain.read_text()
    read: list[tuple[Path, str, int]] = []
    for path in files:
        try:
            _domain, problem = read_files(domain, path)
        except PddlError as exc:
            if not skip_bad:
                raise
            report.rejected.append(str(exc))
            continue
        read.append((path, path.read_text(), len(problem.objects)))
    tiers = tiers_by_objects([n for _p, _t, n in read]) if read else []
    instances: list[PddlInstance] = []
    counters: dict[int, int] = {}
    for (path, text, n), tier in progress(list(zip(read, tiers, strict=True)), f"import {name}"):
        try:
            reference, _steps = solve(domain_text, text, budget_s)
        except NoPlan as exc:
            if not skip_bad:
                raise PddlError(f"{path}: {exc}") from exc
            report.rejected.append(f"{path}: {exc}")
            continue
        index = counters.get(tier, 0)
        counters[tier] = index + 1
        instances.append(PddlInstance(task=name, id=instance_id(tier, index), tier=tier, seed=0, problem=text,
                                      objects=n, reference=reference, source=path.name))
        report.seconds.append(reference.seconds)
    write_family(name, domain_text, instances, budget_s, sorted(counters))
    PddlTask(name)  # the family now resolves by name
    report.imported = len(instances)
    report.proven = sum(bool(i.reference and i.reference.proven) for i in instances)
    report.tiers = len(counters)
    return report


def write_family(name: str, domain_text: str, instances: list[PddlInstance], budget_s: float, tiers: list[int]) -> None:
    """The family's files: domain, instances (an existing family's replaced), spec and run config."""
    directory = instances_dir(name)
    if directory.is_dir():
        shutil.rmtree(directory)
    directory.mkdir(parents=True)
    domain_file(name).write_text(domain_text)
    for inst in instances:
        write_instance(inst, directory)
    by_tier = {t: [i.objects for i in instances if i.tier == t] for t in tiers}
    spec = {"task": name, "version": 1,
            "description": "A PDDL family imported with `python -m csp.tasks import-pddl`; tiers by object count.",
            "per_tier": max([len(v) for v in by_tier.values()] or [1]), "seed": 0,
            "tiers": [{"objects_min": min(v), "objects_max": max(v)} for v in by_tier.values()] or [{}],
            "limits": {"reference_budget_s": budget_s}}
    tasks_root().mkdir(parents=True, exist_ok=True)
    spec_path(name).write_text(dump_yaml(spec))
    conf = conf_root() / "task"
    conf.mkdir(parents=True, exist_ok=True)
    (conf / f"{name}.yaml").write_text(f"# Task {name}: imported PDDL family in tasks/{name}.yaml and tasks/{name}/\n"
                                       f"name: {name}\npddl_in_prompt: false\n")
