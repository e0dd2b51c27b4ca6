"""`python -m csp.bench grid`: how long an experiment's whole grid takes offline with the `oracle` model.

Each cell of the experiment (conf/experiment/<name>.yaml, its sweeper's parameters; the model is
replaced by the oracle) runs on a sample, the first `--per-tier` instances of every tier, as one
run at the grid's concurrency, in this process, cells one after another as Hydra's launcher runs
them. A cell's estimate is its set-up time (building the run: task, instances, method, LMs) plus
its instances' seconds summed tier by tier (each tier's sampled mean x its number of instances),
divided by the parallelism the sample run reached (its instances' seconds over its wall time).
Per cell it prints the seconds per instance, each instance's share of the wall time (its own seconds
over that parallelism: at concurrency 8 an instance's own seconds include the others it ran beside),
as the mean over all tiers and the top tier's sampled mean, and the cell's estimated wall time;
then the whole grid's estimate. With `--full`
every cell then runs on all its instances and its measured wall time is printed beside its
estimate, and the whole grid's beside the grid's. Run folders go under `--out` (outputs/ by default,
which git ignores).
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import os
import statistics
import sys
import time
from collections import Counter, defaultdict
from collections.abc import Iterator
from datetime import datetime
from pathlib import Path

import yaml
from pydantic import BaseModel, Field

from csp.conf import CONF_DIR
from csp.run.compose import group_options
from csp.tasks.base import Instance


class Cell(BaseModel):
    """One run of the grid: its command-line overrides and a short name."""

    name: str
    overrides: list[str]


class CellRun(BaseModel):
    """One timed run of a cell: on the sample or on every instance."""

    instances: int
    setup_s: float = Field(description="building the run: task, instances, method and LMs")
    wall_s: float = Field(description="evaluating the instances, after the set-up")
    seconds: dict[str, float] = Field(description="each instance's own seconds, by instance id")
    tiers: dict[str, int] = Field(description="each instance's tier, by instance id")
    solved: int
    unsolved: dict[str, int] = Field(default_factory=dict, description="strict failures by reason code")
    why: dict[str, str] = Field(default_factory=dict, description="why the step-wise oracle left an instance "
                                "unsolved (proven or not), by instance id")

    @property
    def parallelism(self) -> float:
        """The instances' seconds over the wall time: how many the run kept busy at once."""
        return max(sum(self.seconds.values()) / self.wall_s, 1.0) if self.wall_s > 0 else 1.0


class CellEstimate(BaseModel):
    """A cell's extrapolation from its sample to every instance."""

    cell: str
    instances: int
    mean_s: float = Field(description="wall seconds per instance over all tiers (sampled tier means, weighted)")
    top_tier: int
    top_tier_s: float = Field(description="wall seconds per instance of the top tier (its sampled mean)")
    wall_s: float = Field(description="estimated wall time of the whole cell")


def experiment_cells(experiment: str) -> list[Cell]:
    """The cells of conf/experiment/<experiment>.yaml with the model replaced by the oracle."""
    path = CONF_DIR / "experiment" / f"{experiment}.yaml"
    if not path.is_file():
        raise ValueError(f"unknown experiment {experiment!r}; choose one of: {', '.join(group_options('experiment'))}")
    params = ((yaml.safe_load(path.read_text()) or {}).get("hydra", {}).get("sweeper", {}).get("params")) or {}
    axes: list[list[str]] = []
    for key, values in params.items():
        if key == "model":
            continue
        text = str(values)
        if "(" in text:  # range(...), choice(...): the shipped experiments list their values
            raise ValueError(f"experiment {experiment}: sweep {key}={text} is not a plain list of values")
        axes.append([f"{key}={v.strip()}" for v in text.split(",")])
    return [Cell(name=" ".join(o.split("=", 1)[1] for o in combo), overrides=[*combo, "model=oracle"])
            for combo in itertools.product(*axes)]


def sample_ids(instances: list[Instance], per_tier: int) -> list[str]:
    """The first `per_tier` instances of every tier, in the store's order."""
    taken: Counter[int] = Counter()
    ids = []
    for inst in instances:
        if taken[inst.tier] < per_tier:
            taken[inst.tier] += 1
            ids.append(inst.id)
    return ids


@contextlib.contextmanager
def stdout_kept() -> Iterator[None]:
    """File descriptor 1 points where it did before, however the code run inside left it.

    A cell's code may swap fd 1 process-wide (boxnet3d's simulator sends pybullet's C banners to /dev/null
    while it connects); two instances doing so in threads at once can leave fd 1 on /dev/null, and every
    later row of the table would be lost without a word."""
    sys.stdout.flush()
    try:
        saved = os.dup(1)
    except OSError:  # no stdout to keep
        yield
        return
    try:
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


def run_cell(cell: Cell, out_dir: Path, extra: list[str]) -> tuple[CellRun, list[Instance]]:
    """Run one cell (its overrides plus `extra`) into `out_dir`; the timings and every instance of its split."""
    with stdout_kept():
        return _run_cell(cell, out_dir, extra)


def _run_cell(cell: Cell, out_dir: Path, extra: list[str]) -> tuple[CellRun, list[Instance]]:
    from csp.run.compose import compose_settings
    from csp.run.evaluation import Evaluation

    t0 = time.perf_counter()
    evaluation = Evaluation(compose_settings(*cell.overrides, "runner.progress=false", *extra), out_dir,
                            echo=lambda _: None)
    setup = time.perf_counter() - t0
    t0 = time.perf_counter()
    records = evaluation.run()
    wall = time.perf_counter() - t0
    failed = Counter(r.strict.code or "failed" for r in records if not r.success_strict)
    return CellRun(instances=len(records), setup_s=setup, wall_s=wall,
                   seconds={r.instance_id: r.seconds for r in records}, tiers={r.instance_id: r.tier for r in records},
                   solved=sum(r.success_strict for r in records), unsolved=dict(failed),
                   why={r.instance_id: r.unsolved.line() for r in records if r.unsolved is not None}), \
        evaluation.all_instances


def estimate(cell: Cell, sample: CellRun, instances: list[Instance]) -> CellEstimate:
    """Extrapolate a cell's sample to all its instances (see the module docstring)."""
    by_tier: dict[int, list[float]] = defaultdict(list)
    for instance_id, seconds in sample.seconds.items():
        by_tier[sample.tiers[instance_id]].append(seconds)
    counts = Counter(inst.tier for inst in instances)
    missing = sorted(set(counts) - set(by_tier))
    if missing:
        raise ValueError(f"{cell.name}: the sample has no instance of tier(s) {missing}")
    serial = sum(counts[t] * statistics.mean(by_tier[t]) for t in counts)
    top, share = max(counts), 1 / sample.parallelism
    return CellEstimate(cell=cell.name, instances=len(instances), mean_s=serial * share / len(instances), top_tier=top,
                        top_tier_s=statistics.mean(by_tier[top]) * share, wall_s=sample.setup_s + serial * share)


def _minutes(seconds: float) -> str:
    return f"{seconds / 60:.1f} min" if seconds >= 60 else f"{seconds:.1f} s"


def _outcome(run: CellRun) -> str:
    failed = ", ".join(f"{n} {code}" for code, n in sorted(run.unsolved.items()))
    why = "".join(f"; {instance_id} {line}" for instance_id, line in sorted(run.why.items()))
    return f"solved {run.solved}/{run.instances}" + (f" ({failed}{why})" if failed else "")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.bench grid", description=__doc__.split("\n\n")[0])
    parser.add_argument("--experiment", default="paper_table1", help="a conf/experiment name (default paper_table1)")
    parser.add_argument("--per-tier", type=int, default=1, help="sampled instances per tier and cell (default 1)")
    parser.add_argument("--concurrency", type=int, default=None, help="instances at once (default: runner.concurrency)")
    parser.add_argument("--backend", choices=["thread", "ray"], default="thread")
    parser.add_argument("--cells", nargs="+", default=None,
                        help="only these cells: each entry's words all in the cell's name ('boxnet', 'boxnet saycan')")
    parser.add_argument("--full", action="store_true", help="then run every cell in full, beside its estimate")
    parser.add_argument("--out", type=Path, default=None, help="run folders (default outputs/bench/grid/<time>)")
    args = parser.parse_args(argv)
    if args.per_tier < 1:
        print("error: --per-tier must be at least 1", file=sys.stderr)
        return 2
    try:
        cells = experiment_cells(args.experiment)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.cells:
        cells = [c for c in cells if any(set(entry.split()) <= set(c.name.split()) for entry in args.cells)]
        if not cells:
            print(f"error: no cell of {args.experiment} matches {args.cells}", file=sys.stderr)
            return 2
    out = args.out or Path("outputs") / "bench" / "grid" / datetime.now().strftime("%Y-%m-%d_%H-%M-%S")
    extra = [f"runner.backend={args.backend}", *([f"runner.concurrency={args.concurrency}"] if args.concurrency else [])]
    print(f"grid {args.experiment}, model=oracle: {len(cells)} cells, sample {args.per_tier} per tier, backend "
          f"{args.backend}; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; runs in {out}", flush=True)
    estimates: list[CellEstimate] = []
    print("| cell | sampled | s/instance mean | top tier s/instance | estimated wall | sample outcome |")
    print("|---|---:|---:|---:|---:|---|", flush=True)
    from csp.run.compose import compose_settings
    from csp.tasks.store import load_instances

    for k, cell in enumerate(cells):
        settings = compose_settings(*cell.overrides)
        ids = sample_ids(load_instances(settings.task.name, settings.split), args.per_tier)
        sample, instances = run_cell(cell, out / "sample" / f"{k:02d}", [*extra, f"ids=[{','.join(ids)}]"])
        est = estimate(cell, sample, instances)
        estimates.append(est)
        print(f"| {cell.name} | {sample.instances} | {est.mean_s:.2f} | {est.top_tier_s:.2f} (tier {est.top_tier}) | "
              f"{_minutes(est.wall_s)} | {_outcome(sample)} |", flush=True)
    total = sum(e.wall_s for e in estimates)
    print(f"full-grid estimate: {_minutes(total)} ({sum(e.instances for e in estimates)} instances); "
          f"load average {os.getloadavg()[0]:.1f}", flush=True)
    if not args.full:
        return 0
    print("\n| cell | instances | estimated wall | measured wall | outcome |")
    print("|---|---:|---:|---:|---|", flush=True)
    began = time.perf_counter()
    all_solved = True
    for k, (cell, est) in enumerate(zip(cells, estimates, strict=True)):
        run, _ = run_cell(cell, out / "full" / f"{k:02d}", extra)
        all_solved &= run.solved == run.instances
        print(f"| {cell.name} | {run.instances} | {_minutes(est.wall_s)} | {_minutes(run.setup_s + run.wall_s)} | "
              f"{_outcome(run)} |", flush=True)
    print(f"full grid: measured {_minutes(time.perf_counter() - began)} beside the estimate {_minutes(total)}; "
          f"load average {os.getloadavg()[0]:.1f}", flush=True)
    return 0 if all_solved else 1
