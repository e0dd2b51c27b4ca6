"""The compiled program beside the plain method on the test split: two ordinary runs (csp.run.evaluation),
resumable like any run, whose success, calls and cost go into optimize.json and optimize.md.

The plain run's folder can be shared (`optimize.plain_dir`): a sweep over optimisers of one task
evaluates the plain method once, and each later job finds it finished.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from pydantic import BaseModel

from csp.optimize.job import Prepared
from csp.run.evaluation import Evaluation
from csp.run.labels import method_label
from csp.run.results import ResultRecord

TEST_FILE = "test.json"


class SplitRun(BaseModel):
    """One program's run over the test split."""

    folder: str
    instances: int
    success: float
    calls: int
    cost_usd: float
    cached_calls: int
    seconds: float  # the instances' own evaluation seconds, summed (a shared folder is evaluated once)

    @classmethod
    def of(cls, folder: Path, records: list[ResultRecord]) -> SplitRun:
        n = len(records)
        return cls(folder=str(folder), instances=n, success=sum(r.success_strict for r in records) / max(n, 1),
                   calls=sum(r.lm_calls for r in records), cost_usd=sum(r.cost_usd for r in records),
                   cached_calls=sum(r.cached_calls for r in records), seconds=sum(r.seconds for r in records))


class TestComparison(BaseModel):
    """The plain method and the compiled program on the same test instances."""

    plain: SplitRun
    compiled: SplitRun
    wall_seconds: float

    @property
    def cost_ratio(self) -> float | None:
        """Compiled over plain dollars per instance (None when the plain run cost nothing, e.g. the oracle)."""
        return self.compiled.cost_usd / self.plain.cost_usd if self.plain.cost_usd else None

    @property
    def calls_ratio(self) -> float | None:
        return self.compiled.calls / self.plain.calls if self.plain.calls else None

    def markdown(self) -> str:
        ratio = (lambda v: "—" if v is None else f"{v:.2f}x")  # noqa: E731
        rows = [("plain", self.plain), ("compiled", self.compiled)]
        body = "\n".join(f"| {name} | {r.instances} | {100 * r.success:.1f}% | {r.calls:,} | ${r.cost_usd:.6f} | "
                         f"{r.seconds:.1f} | `{r.folder}` |" for name, r in rows)
        return ("## Test split: compiled beside plain\n\n"
                "| program | instances | success | calls | cost | seconds | run folder |\n"
                "|---|---:|---:|---:|---:|---:|---|\n" + body +
                f"\n\nCost ratio (compiled / plain): {ratio(self.cost_ratio)}; calls ratio: {ratio(self.calls_ratio)}\n")


def plain_folder(p: Prepared, sweep_dir: Path | None) -> Path:
    """The plain method's test run folder: the configured one, else one per task, method, model and variant
    under the sweep folder (shared by the sweep's jobs), else inside the run folder."""
    run = p.settings.run
    if p.settings.options.plain_dir:
        return Path(p.settings.options.plain_dir)
    if sweep_dir is None:
        return p.out_dir / "test_plain"
    variant = "" if run.variant == "plain" else f"_{run.variant}"
    # The method's label names every setting that differs from its defaults: jobs share a folder only
    # when they run the same plain method.
    label = method_label({**run.method.params(), "program": None})
    return sweep_dir / "plain" / f"{run.task.name}_{label}_{run.model.id}{variant}"


def compare_on_test(p: Prepared, program: Path, sweep_dir: Path | None = None) -> str:
    """Run the plain method and the compiled program on the test split; add the comparison to the reports."""
    run = p.settings.run
    plain_dir = plain_folder(p, sweep_dir)
    compiled_dir = p.out_dir / "test_compiled"
    plain = run.model_copy(update={"split": "test", "method": run.method.model_copy(update={"program": None})})
    compiled = run.model_copy(update={"split": "test",
                                      "method": run.method.model_copy(update={"program": str(program)})})
    started = time.perf_counter()
    runs = {}
    for name, settings, folder in (("plain", plain, plain_dir), ("compiled", compiled, compiled_dir)):
        evaluation = Evaluation(settings, folder, echo=lambda m: print(m, file=sys.stderr))
        runs[name] = SplitRun.of(folder, evaluation.run())
    result = TestComparison(plain=runs["plain"], compiled=runs["compiled"], wall_seconds=time.perf_counter() - started)
    (p.out_dir / TEST_FILE).write_text(result.model_dump_json(indent=1))
    report = json.loads((p.out_dir / "optimize.json").read_text())
    report["test"] = {**result.model_dump(), "cost_ratio": result.cost_ratio, "calls_ratio": result.calls_ratio}
    (p.out_dir / "optimize.json").write_text(json.dumps(report, indent=1))
    text = result.markdown()
    with (p.out_dir / "optimize.md").open("a") as md:
        md.write("\n" + text)
    return text
