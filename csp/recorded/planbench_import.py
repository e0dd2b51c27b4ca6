"""`python -m csp.tasks import-planbench DIR`: PlanBench's sets as PDDL families, its result files as recorded runs."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from functools import cache
from pathlib import Path

from pydantic import BaseModel, Field

from csp.recorded.judge import judge_extracted, judge_raw, with_second_opinion
from csp.recorded.planbench import PlanbenchSet, ResultFile, find_sets, read_result_file, result_files
from csp.recorded.runs import RecordedRun, recorded_record
from csp.run.external import RecordedOrigin
from csp.tasks.pddl.family import PddlInstance, PddlTask
from csp.tasks.pddl.importer import ImportReport, import_pddl
from csp.tasks.pddl.reader import PddlError, read_domain
from csp.tasks.store import SpecError, benchmark_id, instances_of

Progress = Callable[[list, str], Iterable]
PREFIX = "planbench_"


class SetImport(BaseModel):
    """One set: the family it became (or why it was refused) and how long the import took."""

    set: str
    family: str
    report: ImportReport | None = None
    refused: str | None = None
    reused: bool = False
    seconds: float = 0.0


class RunWritten(BaseModel):
    """One result file turned into a run folder."""

    file: str
    folder: Path
    answers: int = 0
    written: int = 0
    kept: int = Field(default=0, description="already in the folder from an earlier import")
    no_answer: int = Field(default=0, description="records storing neither a response nor an extracted plan")
    no_instance: list[int] = Field(default_factory=list, description="instance numbers the family does not hold")
    comparable: bool = True
    why_not: str = ""


def family_name(set_name: str) -> str:
    """The family a set becomes: planbench_<set>."""
    return PREFIX + set_name


def _existing(name: str, found: PlanbenchSet) -> ImportReport | None:
    """The report of a family already imported from this set's problems (same domain, every problem there)."""
    from csp.tasks.pddl.family import domain_file

    if not domain_file(name).is_file() or domain_file(name).read_text() != found.domain.read_text():
        return None
    try:
        held = instances_of(PddlInstance, name)
    except (SpecError, OSError):
        return None
    if {i.source for i in held} != {p.name for p in found.problems.glob("*.pddl")}:
        return None
    return ImportReport(name=name, imported=len(held), proven=sum(bool(i.reference and i.reference.proven) for i in held),
                        tiers=len({i.tier for i in held}))


def import_set(found: PlanbenchSet, budget_s: float, progress: Progress, *, reuse: bool = False) -> SetImport:
    """The set as a PDDL family (references by Fast Downward, problem files' names kept), or why it is refused;
    with `reuse`, a family already imported from the same files is kept as it is."""
    name, began = family_name(found.config.name), time.perf_counter()
    kept = _existing(name, found) if reuse else None
    if kept is not None:
        return SetImport(set=found.config.name, family=name, report=kept, reused=True)
    try:
        read_domain(found.domain.read_text(), str(found.domain))  # refuse the whole set in one line, not per problem
        report = import_pddl(found.domain, [str(found.problems)], name, budget_s, skip_bad=True, progress=progress)
    except PddlError as exc:
        return SetImport(set=found.config.name, family=name, refused=str(exc), seconds=time.perf_counter() - began)
    return SetImport(set=found.config.name, family=name, report=report, seconds=time.perf_counter() - began)


@cache
def _by_source(family: str) -> dict[str, PddlInstance]:
    return {inst.source: inst for inst in instances_of(PddlInstance, family) if inst.source}


def write_run(found: PlanbenchSet, file: ResultFile, root: Path, out: Path) -> RunWritten:
    """The result file's answers judged under both readings into `out/<set>/<model>/<prompt>/`."""
    family = family_name(found.config.name)
    task = PddlTask(family)
    instances = _by_source(family)
    benchmark = benchmark_id(family, instances.values())
    folder = out / file.set / file.model / file.prompt
    run = RecordedRun(folder)
    written = RunWritten(file=str(file.path.relative_to(root)), folder=folder, answers=len(file.answers),
                         comparable=file.plan_is_what_val_judged, why_not=file.why_not)
    for answer in file.answers:
        instance = instances.get(found.config.instances_template.format(answer.instance))
        if instance is None:
            written.no_instance.append(answer.instance)
            continue
        if answer.raw is None and answer.extracted is None:
            written.no_answer += 1
            continue
        readings = []
        if answer.extracted is not None:
            readings.append(with_second_opinion(task, instance, judge_extracted(task, instance, answer.extracted),
                                                answer.extracted, answer.label))
        if answer.raw is not None:
            readings.append(judge_raw(task, instance, answer.raw, found.config.actions, found.config.encoded_objects))
        origin = RecordedOrigin(source="planbench", file=written.file, prompt=file.prompt, external_label=answer.label,
                                readings=readings, comparable=file.plan_is_what_val_judged, why_not_comparable=file.why_not)
        if run.add(recorded_record(instance, origin, file.model, benchmark)):
            written.written += 1
        else:
            written.kept += 1
    return written


class GroundTruthCheck(BaseModel):
    """PlanBench's own plans of a set against csp's validator and references."""

    plans: int = 0
    valid: int = 0
    shorter_than_bound: list[str] = Field(default_factory=list, description="sources whose plan beats csp's bound")
    longer_than_reference: int = 0

    def summary(self, set_name: str) -> str:
        """One line for the command's output."""
        return (f"{set_name}: PlanBench's ground-truth plans: {self.valid} of {self.plans} valid by csp, "
                f"{len(self.shorter_than_bound)} shorter than csp's lower bound"
                f"{' (' + ', '.join(self.shorter_than_bound[:5]) + ')' if self.shorter_than_bound else ''}, "
                f"{self.longer_than_reference} longer than csp's reference")


def check_ground_truths(found: PlanbenchSet, files: list[ResultFile]) -> GroundTruthCheck:
    """Each instance's ground-truth plan (the first file storing one) judged by csp and set against the bound."""
    task, instances = PddlTask(family_name(found.config.name)), _by_source(family_name(found.config.name))
    plans: dict[str, list[str]] = {}
    for file in files:
        for answer in file.answers:
            source = found.config.instances_template.format(answer.instance)
            if answer.ground_truth and source in instances:
                plans.setdefault(source, answer.ground_truth)
    check = GroundTruthCheck(plans=len(plans))
    for source, lines in sorted(plans.items()):
        instance = instances[source]
        check.valid += judge_extracted(task, instance, lines).verdict.valid
        if instance.reference is not None:
            if len(lines) < instance.reference.lower_bound:
                check.shorter_than_bound.append(source)
            check.longer_than_reference += len(lines) > instance.reference.cost
    return check


def import_planbench(root: Path, sets: list[str] | None, budget_s: float, out: Path, progress: Progress,
                     echo: Callable[[str], None], *, reuse: bool = False) -> tuple[list[SetImport], list[RunWritten]]:
    """Every set found (or those named) as a family, then every result file of each imported set as a run folder."""
    found = {s.config.name: s for s in find_sets(root)}
    wanted = sets or sorted(found)
    unknown = [s for s in wanted if s not in found]
    if unknown:
        raise PddlError(f"no set {', '.join(map(repr, unknown))} in {root} (sets there: {', '.join(sorted(found))})")
    imports, runs = [], []
    for name in wanted:
        done = import_set(found[name], budget_s, progress, reuse=reuse)
        imports.append(done)
        if done.refused is not None:
            echo(f"{name}: refused: {done.refused}")
            continue
        assert done.report is not None
        echo(f"{done.report.summary()} ({'kept from an earlier import' if done.reused else f'{done.seconds:.1f} s'})")
        _by_source.cache_clear()
        files = [read_result_file(path, name) for path in result_files(root, name)]
        for file in progress(files, f"judge {name}"):
            runs.append(write_run(found[name], file, root, out))
        echo(check_ground_truths(found[name], files).summary(name))
    return imports, runs
