"""One run: a method and model over the selected instances of one task, into a folder; resumable,
rate- and cost-limited.

Results are appended one line per finished instance (its transcript written first), and a
restarted run skips what is already there.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

from csp.provenance import assignment
from csp.run.evaluate import Evaluator, InstanceOutcome
from csp.run.identity import check_same_run
from csp.run.limits import Budget, CostMeter, RateLimiter, SlotGate
from csp.run.progress import RunProgress
from csp.run.results import RESULTS_FILE, ResultRecord, ResultsFile, write_json_atomic
from csp.run.scheduler import Backend, Scheduler, ThreadBackend
from csp.run.settings import RunSettings


class Evaluation(Evaluator):
    """One run: a method and model over the selected instances of one task, into `out_dir`."""

    def __init__(self, settings: RunSettings, out_dir: Path, *, echo: Callable[[str], None] = print):
        self.budget = Budget(settings.runner.max_cost_usd)
        limiter = [RateLimiter(SlotGate(settings.runner.max_rpm).wait_s)] if settings.runner.max_rpm else []
        super().__init__(settings, callbacks=[CostMeter(self.budget), *limiter])
        self.out_dir = Path(out_dir)
        self.echo = echo
        self.results = ResultsFile(self.out_dir / RESULTS_FILE)
        check_same_run(self.out_dir, settings, self.benchmark)

    def finish(self, outcome: InstanceOutcome) -> None:
        """Store one finished instance: its transcript first, then its results line (the commit point)."""
        record = outcome.record
        t0 = time.perf_counter()
        write_json_atomic(self.out_dir / "transcripts" / f"{record.instance_id}.json",
                          outcome.transcript.model_dump())
        record.timing["write_s"] = time.perf_counter() - t0
        self.results.append(record)

    def backend(self) -> Backend:
        """Where the instances run: threads of this process, or Ray tasks."""
        if self.settings.runner.backend == "ray":
            from csp.run.ray_backend import RayBackend  # Ray is an optional dependency

            return RayBackend(self.settings, self.budget)
        return ThreadBackend(self, self.settings.runner.concurrency)

    def run(self) -> list[ResultRecord]:
        """Evaluate every selected instance not already in the results file."""
        selected = {i.id for i in self.instances}
        done = self.results.finished_ids() & selected
        todo = [inst for inst in self.instances if inst.id not in done]
        self.budget.spent = sum(r.cost_usd for r in self.results.read() if r.instance_id in selected)
        if done:
            self.echo(f"resuming: {len(done)} instances already finished, {len(todo)} to go")
        scheduler = Scheduler(self.backend(), concurrency=self.settings.runner.concurrency, budget=self.budget)
        with RunProgress(total=len(todo), enabled=self.settings.runner.progress, label=self.label()) as progress:

            def finished(outcome: InstanceOutcome) -> None:
                self.finish(outcome)
                progress.advance(outcome.record, self.budget.spent)

            left = scheduler.run(todo, finished)
        if left:
            self.echo(f"budget of ${self.budget.cap:.2f} reached (spent ${self.budget.spent:.4f}): "
                      f"{left} instances not started; re-run the same folder to continue")
        return [r for r in self.results.read() if r.instance_id in selected]

    def label(self) -> str:
        """The progress bar's title."""
        return f"{self.task.name} · {self.method_label} · {assignment(self.role_models)}"
