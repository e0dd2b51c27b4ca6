"""One run: a method and model over the selected instances of one task, into a folder; resumable,
rate- and cost-limited.

Results are appended one line per ended instance (its transcript written first), and a restarted
run skips what is already finished. An instance that met an infrastructure fault is recorded but not
finished, so the restart tries it again; a fatal fault (a rejected key, an exhausted quota) halts the
run at once, and what was recorded stays.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path

from pydantic import BaseModel, Field

from csp.faults import Fault, describe_counts
from csp.provenance import assignment
from csp.run.estimate import first_instance_estimate
from csp.run.evaluate import Evaluator, InstanceOutcome
from csp.run.identity import check_same_run
from csp.run.limits import Budget, CostMeter, RateLimiter, SlotGate
from csp.run.lock import RunLock
from csp.run.progress import RunProgress
from csp.run.results import RESULTS_FILE, ResultRecord, ResultsFile, write_json_atomic
from csp.run.scheduler import Backend, Scheduler, ThreadBackend
from csp.run.settings import RunSettings


class RunEnd(BaseModel):
    """How a run ended: the budget's figures, a halt, and the instances left without a result."""

    cap_usd: float | None = None
    spent_usd: float = Field(default=0.0, description="every attempt's spend, faulted attempts included")
    budget_reached: bool = False
    not_started: int = 0
    halted_by: Fault | None = Field(default=None, description="the fatal fault that stopped the run")
    not_evaluated: dict[str, int] = Field(default_factory=dict, description="instances whose latest attempt met "
                                          "an infrastructure fault, by reason: to be tried again on resume")

    @property
    def overshoot_usd(self) -> float:
        """How far spending went past the cap (0 when it did not)."""
        return max(self.spent_usd - self.cap_usd, 0.0) if self.cap_usd is not None else 0.0

    def lines(self) -> list[str]:
        """What the summary says of the run's end, one sentence each."""
        out = []
        if self.cap_usd is not None:
            state = "reached" if self.budget_reached else "not reached"
            over = f", ${self.overshoot_usd:.4f} past it by the instances in flight" if self.overshoot_usd else ""
            out.append(f"Budget: cap ${self.cap_usd:.2f} {state}; spent ${self.spent_usd:.4f}{over}"
                       + (f"; {self.not_started} instances not started." if self.not_started else "."))
        if self.halted_by is not None:
            out.append(f"Halted: {self.halted_by.message}.")
        if self.not_evaluated:
            out.append(f"Not evaluated: {sum(self.not_evaluated.values())} ({describe_counts(self.not_evaluated)}); "
                       "infrastructure faults are not results and a resumed run tries them again.")
        return out


class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped the run: how many selected instances have a result, and how many in flight were dropped."""

    def __init__(self, *, recorded: int, selected: int, dropped: int):
        super().__init__(f"{recorded} of {selected} instances finished")
        self.recorded, self.selected, self.dropped = recorded, selected, dropped

    def describe(self) -> str:
        dropped = f" ({self.dropped} in flight were dropped and run again on resume)" if self.dropped else ""
        return f"{self.recorded} of {self.selected} instances finished{dropped}"


class Evaluation(Evaluator):
    """One run: a method and model over the selected instances of one task, into `out_dir`."""

    def __init__(self, settings: RunSettings, out_dir: Path, *, echo: Callable[[str], None] = print):
        self.budget = Budget(settings.runner.max_cost_usd)
        limiter = [RateLimiter(SlotGate(settings.runner.max_rpm).wait_s)] if settings.runner.max_rpm else []
        super().__init__(settings, callbacks=[CostMeter(self.budget), *limiter])
        self.out_dir = Path(out_dir)
        self.echo = echo
        self.results = ResultsFile(self.out_dir / RESULTS_FILE)
        # Held until the run ends: a second run on this folder would evaluate (and pay for) everything again.
        self.lock = RunLock(self.out_dir).acquire()
        try:
            check_same_run(self.out_dir, settings, self.benchmark)
        except BaseException:
            self.lock.release()
            raise
        self.halted_by: Fault | None = None
        self.end = RunEnd(cap_usd=settings.runner.max_cost_usd)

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
        """Evaluate every selected instance not already finished; `self.end` says how the run ended.

        The folder's lock is released when it returns, however it ends (an interrupt included)."""
        try:
            return self._run()
        finally:
            self.lock.release()

    def _run(self) -> list[ResultRecord]:
        selected = {i.id for i in self.instances}
        before = [r for r in self.results.read() if r.instance_id in selected]  # one read of the file at start
        warning = self.results.unreadable_warning()
        if warning:
            self.echo(f"warning: {warning}")
        done = {r.instance_id for r in before if r.evaluated}
        todo = [inst for inst in self.instances if inst.id not in done]
        # Every attempt was paid for, those that met an infrastructure fault too.
        self.budget.spent = self.results.spent_usd(selected)
        if self.budget.cap is not None and todo:
            self.budget.first_estimate = first_instance_estimate(self.roles, self.program,
                                                                 self.task.prompt(todo[0]))
        retried = [r.instance_id for r in before if not r.evaluated]
        if done or retried:
            again = f" ({len(retried)} of them again after infrastructure faults)" if retried else ""
            self.echo(f"resuming: {len(done)} instances already finished, {len(todo)} to go{again}")
        scheduler = Scheduler(self.backend(), concurrency=self.settings.runner.concurrency, budget=self.budget,
                              halted=lambda: self.halted_by is not None)
        with RunProgress(total=len(todo), enabled=self.settings.runner.progress, label=self.label()) as progress:

            def finished(outcome: InstanceOutcome) -> None:
                self.finish(outcome)
                fault = outcome.record.fault
                if fault is not None and fault.fatal and self.halted_by is None:
                    self.halted_by = fault
                progress.advance(outcome.record, self.budget.spent)

            try:
                left = scheduler.run(todo, finished)
            except KeyboardInterrupt:
                recorded = {r.instance_id for r in self.results.read() if r.evaluated} & selected
                raise RunInterrupted(recorded=len(recorded), selected=len(selected),
                                     dropped=scheduler.dropped) from None
        records = [r for r in self.results.read() if r.instance_id in selected]
        self.end = RunEnd(cap_usd=self.budget.cap, spent_usd=self.budget.spent, not_started=left,
                          budget_reached=self.budget.exhausted or (bool(left) and self.halted_by is None),
                          halted_by=self.halted_by,
                          not_evaluated=dict(Counter(r.fault.reason for r in records
                                                     if not r.evaluated and r.fault is not None)))
        if left and self.halted_by is None:
            self.echo(f"budget of ${self.budget.cap:.2f} reached (spent ${self.budget.spent:.4f}): "
                      f"{left} instances not started; re-run the same folder to continue")
        return records

    def label(self) -> str:
        """The progress bar's title."""
        return f"{self.task.name} · {self.method_label} · {assignment(self.role_models)}"
