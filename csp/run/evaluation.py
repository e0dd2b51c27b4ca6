"""Evaluation of a method over a task's instances: concurrent, resumable, rate- and cost-limited.

Each instance runs in its own worker with its own copy of the program and of every role's LM
(so histories, usage and transcripts never mix); results are appended one line per finished
instance, and a restarted run skips what is already there.
"""

from __future__ import annotations

import json
import logging
import threading
import time
import traceback
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import dspy
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.callback import BaseCallback

from csp import sandbox
from csp.context import evaluating
from csp.lm import (
    ROLES,
    ModelConfig,
    build_lm,
    call_settings,
    check_credentials,
    entry_tokens,
    is_cached,
    real_cost,
    usage_of,
)
from csp.methods import build_method
from csp.methods.base import candidate_answers, method_label
from csp.provenance import (
    LoadedProgram,
    ProgramError,
    assignment,
    check_program_roles,
    read_program,
    role_models,
)
from csp.published.paper.reading import PaperReading, released_verdict
from csp.run.callinfo import Usage
from csp.run.results import BenchmarkId, ResultRecord, ResultsFile, write_json_atomic
from csp.run.settings import RunSettings
from csp.tasks.base import Instance, Scoring, Task, Verdict, get_task
from csp.tasks.store import benchmark_id, load_instances
from csp.variants import view_of

log = logging.getLogger(__name__)


# -- limits shared by every worker ----------------------------------------------------------
class RateLimiter(BaseCallback):
    """Spaces LM requests to at most `max_rpm` per minute across all threads."""

    def __init__(self, max_rpm: float):
        self.interval = 60.0 / max_rpm
        self._next = time.monotonic()
        self._lock = threading.Lock()

    def on_lm_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        with self._lock:
            now = time.monotonic()
            slot = max(now, self._next)
            self._next = slot + self.interval
        if slot > now:
            time.sleep(slot - now)


class CallTimer(BaseCallback):
    """Measures wall time spent inside LM calls, per thread, so phases outside the LM are known."""

    def __init__(self) -> None:
        self._starts: dict[str, float] = {}
        self._local = threading.local()

    def on_lm_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        self._starts[call_id] = time.perf_counter()

    def on_lm_end(self, call_id: str, outputs: Any, exception: BaseException | None = None) -> None:
        start = self._starts.pop(call_id, None)
        if start is not None:
            self._local.total = getattr(self._local, "total", 0.0) + time.perf_counter() - start

    def take(self) -> float:
        total = getattr(self._local, "total", 0.0)
        self._local.total = 0.0
        return total


class Budget:
    """Money spent so far; no new instance starts once the cap is reached."""

    def __init__(self, cap_usd: float | None, spent: float = 0.0):
        self.cap = cap_usd
        self.spent = spent
        self._lock = threading.Lock()

    def add(self, usd: float) -> None:
        with self._lock:
            self.spent += usd

    @property
    def exhausted(self) -> bool:
        return self.cap is not None and self.spent >= self.cap


class CostMeter(BaseCallback):
    """Adds each LM call's cost to the budget as the call ends, so in-flight spending counts at once."""

    def __init__(self, budget: Budget):
        self.budget = budget
        self._lms: dict[str, Any] = {}
        self._counted: set[str] = set()
        self._lock = threading.Lock()

    def on_lm_start(self, call_id: str, instance: Any, inputs: dict[str, Any]) -> None:
        self._lms[call_id] = instance

    def on_lm_end(self, call_id: str, outputs: Any, exception: BaseException | None = None) -> None:
        lm = self._lms.pop(call_id, None)
        if lm is None:
            return
        cost = 0.0
        with self._lock:
            # History entries by uuid, so calls a method makes in parallel are each counted once.
            for entry in list(getattr(lm, "history", [])):
                key = entry.get("uuid")
                if key and key not in self._counted:
                    self._counted.add(key)
                    cost += real_cost(entry)  # a call DSPy's cache answered spent nothing
        self.budget.add(cost)


# -- selection ---------------------------------------------------------------------------------
def select(instances: list[Instance], *, n: int | None, tiers: list[int] | None, ids: list[str] | None) -> list[Instance]:
    """The instances a run evaluates, in stored order; unknown ids and tiers are errors."""
    chosen = instances
    if ids:
        known = {inst.id for inst in instances}
        missing = [i for i in ids if i not in known]
        if missing:
            raise ValueError(f"unknown instance ids: {', '.join(missing)}")
        wanted = set(ids)
        chosen = [inst for inst in chosen if inst.id in wanted]
    if tiers:
        present = {inst.tier for inst in instances}
        missing_tiers = [t for t in tiers if t not in present]
        if missing_tiers:
            raise ValueError(f"unknown tiers: {missing_tiers}; the task has tiers {sorted(present)}")
        chosen = [inst for inst in chosen if inst.tier in set(tiers)]
    return chosen[:n] if n else chosen


# -- one instance --------------------------------------------------------------------------------
def role_of(predictor_name: str, program: dspy.Module) -> str:
    """The model role (task, check, steer) a predictor of `program` is served by."""
    mapping: dict[str, str] = getattr(program, "ROLE_OF", {"check_llm": "check", "steer_llm": "steer"})
    for prefix, role in mapping.items():
        if predictor_name == prefix or predictor_name.startswith(prefix + "."):
            return role
    return "task"


def lm_usage(history: list[dict[str, Any]]) -> Usage:
    """Calls, tokens and dollars over LM history entries; calls DSPy's cache answered apart and free."""
    return usage_of(history)


def transcript_calls(role: str, history: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """History entries as the transcript stores them, tagged with their role.

    A call DSPy's cache answered says so: `cached` true, `cost` 0, and the original reply's usage and
    price under `cached_usage` and `cached_cost`.
    """
    calls = []
    for entry in history:
        call = {"role": role, "model": entry.get("model"), "response_model": entry.get("response_model"),
                "messages": entry.get("messages"), "outputs": entry.get("outputs"), "usage": entry.get("usage"),
                "cost": real_cost(entry), "cached": is_cached(entry), "timestamp": entry.get("timestamp")}
        if call["cached"]:
            tokens_in, tokens_out = entry_tokens(entry)
            call["cached_usage"] = {"prompt_tokens": tokens_in, "completion_tokens": tokens_out}
            call["cached_cost"] = entry.get("cost")
        calls.append(call)
    return calls


def paper_verdict(task: Task, instance: Instance, pred: dspy.Prediction) -> Verdict:
    """The published evaluation of a prediction under `paper` scoring.

    A task with a released checker declares (`paper_reading`) which texts its released evaluation
    judges: the program's output after the too-long rule, and for most tasks the last response
    too (csp.published.paper.reading). A task without one is solved when any of the final answer,
    the program output or the response text passes.
    """
    reading: PaperReading | None = getattr(task, "paper_reading", None)
    if reading is not None:
        return released_verdict(reading, pred, lambda text: task.check(instance, text, Scoring.PAPER))
    first: Verdict | None = None
    for text in candidate_answers(pred):
        verdict = task.check(instance, text, Scoring.PAPER)
        if verdict.valid:
            return verdict
        first = first or verdict
    return first or Verdict.fail("no_answer", "the method produced no answer")


class Evaluator:
    """The per-instance half of a run: the task, its instances, the program and each role's LM.

    Built from the settings alone, so a Ray worker rebuilds it rather than receiving the oracle's
    custom engine or a compiled program over the wire.
    """

    def __init__(self, settings: RunSettings, *, callbacks: list[BaseCallback] | None = None,
                 limiter: BaseCallback | None = None):
        self.settings = settings
        self.task = get_task(settings.task.name)
        # Options of conf/task that change the question (e.g. pddl_in_prompt) are applied by tasks that
        # take them, and recorded with every result of such a task.
        self.task_options = dict(settings.task.model_extra or {}) if hasattr(self.task, "configure") else {}
        if self.task_options:
            self.task = self.task.configure(**self.task_options)
        self.all_instances = load_instances(settings.task.name, settings.split)
        self.benchmark = benchmark_id(settings.task.name, self.all_instances)
        self.instances = select(self.all_instances, n=settings.n, tiers=settings.tiers, ids=settings.ids)
        self.roles: dict[str, ModelConfig] = {role: settings.roles.get(role, settings.model) for role in ROLES}
        check_credentials(list(self.roles.values()))
        self.role_models = role_models(self.roles)
        self.loaded_program = self._read_program()
        self.program = build_method(settings.method.params(), self.task)
        self.method_label = method_label(settings.method.params(),
                                         program_tag=self.loaded_program.tag if self.loaded_program else None)
        self.timer = CallTimer()
        self.callbacks: list[BaseCallback] = [self.timer, *(callbacks or [])]
        if settings.runner.max_rpm:
            self.callbacks.append(limiter or RateLimiter(settings.runner.max_rpm))
        self._base_lms = {role: build_lm(cfg, task=self.task, instances=self.all_instances,
                                         variant=settings.variant)
                          for role, cfg in self.roles.items()}
        if any(not cfg.is_oracle for cfg in self.roles.values()):
            # LiteLLM loads lazily at the first call; loading it here spares every worker thread
            # from queueing on that import (seconds on a busy machine) when the run starts.
            import litellm  # noqa: F401
        if settings.runner.sandbox_concurrency:
            sandbox.set_concurrency(settings.runner.sandbox_concurrency)

    @property
    def model_label(self) -> str:
        return self.settings.model.id

    @property
    def is_oracle(self) -> bool:
        """An oracle run: any role (task, check or steer) is answered by the reference solver."""
        return any(cfg.is_oracle for cfg in self.roles.values())

    def _read_program(self) -> LoadedProgram | None:
        """The compiled program the config names; refused when made with the oracle for a run of real models."""
        if not self.settings.method.program:
            return None
        loaded, _state = read_program(self.settings.method.program)
        check_program_roles(loaded, self.role_models, allow=self.settings.method.allow_oracle_program)
        return loaded

    def instance(self, instance_id: str) -> Instance:
        """A selected instance by id."""
        return next(inst for inst in self.instances if inst.id == instance_id)

    def _instance_lms(self) -> dict[str, dspy.LM]:
        extra = {"rollout_id": self.settings.seed} if self.settings.seed else {}
        lms = {}
        for role, base in self._base_lms.items():
            lm = base.copy(**extra)
            lm.callbacks = list(self.callbacks)
            lms[role] = lm
        return lms

    def evaluate(self, instance: Instance) -> tuple[ResultRecord, dict[str, Any]]:
        """Run the method on one instance; LM faults become a failed record with their reason."""
        started = time.perf_counter()
        timing: dict[str, float] = {}
        t0 = time.perf_counter()
        # The variant's view renames the prompt and maps answers back before any rule runs.
        view = view_of(self.task, instance, self.settings.variant)
        question = view.prompt(instance)
        timing["prompt_s"] = time.perf_counter() - t0
        lms = self._instance_lms()
        program = self.program.deepcopy()
        if view is not self.task and hasattr(program, "task"):
            program.task = view  # methods choose between program output and text by parsing with it
        for name, predictor in program.named_predictors():
            predictor.lm = lms[role_of(name, program)]
        error = None
        error_trace: str | None = None
        pred: dspy.Prediction | None = None
        trial: ClosedLoop | None = None
        self.timer.take()
        t0 = time.perf_counter()
        try:
            with dspy.context(lm=lms["task"], adapter=ChatAdapter()), evaluating(instance):
                if getattr(self.task, "closed_loop", False):
                    trial = ClosedLoop(self.task, instance, program, self.settings.task.model_extra or {}, view=view)
                    pred = trial.run()
                else:
                    pred = program(question=question, problem=instance)
        except Exception as exc:  # recorded, never fatal: the run goes on with the next instance
            error = f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"
            # The transcript keeps where it failed (the innermost frames: a RecursionError has a thousand).
            error_trace = traceback.format_exc(limit=-20)[-20000:]
            log.warning("instance %s failed: %s", instance.id, error)
        timing["method_s"] = time.perf_counter() - t0
        timing["lm_s"] = self.timer.take()
        trace = pred.trace if pred is not None else []
        timing["sandbox_s"] = sandbox_seconds(trace)
        t0 = time.perf_counter()
        if pred is not None and trial is not None:
            strict = paper = trial.verdict()
        elif pred is not None:
            strict = view.check(instance, pred.answer, Scoring.STRICT)
            paper = paper_verdict(view, instance, pred)
        else:
            strict = paper = Verdict.fail("lm_error", error or "the method failed")
        timing["validate_s"] = time.perf_counter() - t0
        calls = [c for role, lm in lms.items() for c in transcript_calls(role, lm.history)]
        usage = lm_usage([e for lm in lms.values() for e in lm.history])
        record = ResultRecord(
            instance_id=instance.id, task=self.task.name, tier=instance.tier, split=self.settings.split,
            variant=self.settings.variant,
            method=self.settings.method.name, model=self.model_label, is_oracle=self.is_oracle,
            roles=self.role_models, method_label=self.method_label, program=self.loaded_program,
            finished_at=datetime.now(UTC),
            strict=strict, paper=paper, success_strict=strict.valid, success_paper=paper.valid,
            ratio=strict.metrics.get("ratio"), rounds=int(pred.get("rounds", 0)) if pred else 0,
            stop_reason=str(pred.get("stop_reason", "")) if pred else "error", lm_calls=usage.calls,
            tokens_in=usage.tokens_in, tokens_out=usage.tokens_out, cost_usd=usage.cost_usd,
            cached_calls=usage.cached_calls, cached_tokens_in=usage.cached_tokens_in,
            cached_tokens_out=usage.cached_tokens_out, cached_cost_usd=usage.cached_cost_usd,
            call_settings={role: call_settings(self.roles[role], lm) for role, lm in lms.items()},
            seconds=0.0, timing=timing, error=error,
            benchmark_version=self.benchmark.version, instances_hash=self.benchmark.instances_hash,
            isolation=sandbox.isolation_label(),
            extra={**(dict(pred.get("extra") or {}) if pred is not None else {}),
                   **({"task_options": self.task_options} if self.task_options else {})})
        transcript = {"instance_id": instance.id, "task": self.task.name, "method": self.settings.method.name,
                      "model": self.model_label, "is_oracle": self.is_oracle, "method_label": self.method_label,
                      "roles": {r: m.model_dump() for r, m in self.role_models.items()}, "prompt": question,
                      "variant": self.settings.variant,
                      "answer": pred.answer if pred else None,
                      "program_output": pred.get("program_output") if pred else None,
                      "response_text": pred.get("response_text") if pred else None,
                      "trace": trace, "calls": calls, "strict": strict.model_dump(), "paper": paper.model_dump(),
                      "error": error, "error_trace": error_trace}
        record.seconds = time.perf_counter() - started
        return record, transcript


class Evaluation(Evaluator):
    """One run: a method and model over the selected instances of one task, into `out_dir`."""

    def __init__(self, settings: RunSettings, out_dir: Path, *, echo: Callable[[str], None] = print):
        self.budget = Budget(settings.runner.max_cost_usd)
        super().__init__(settings, callbacks=[CostMeter(self.budget)])
        self.out_dir = Path(out_dir)
        self.echo = echo
        self.results = ResultsFile(self.out_dir / "results.jsonl")
        check_same_run(self.out_dir, settings, self.benchmark)

    def finish(self, record: ResultRecord, transcript: dict[str, Any]) -> None:
        """Store one finished instance: its transcript first, then its results line (the commit point)."""
        t0 = time.perf_counter()
        write_json_atomic(self.out_dir / "transcripts" / f"{record.instance_id}.json", transcript)
        record.timing["write_s"] = time.perf_counter() - t0
        self.results.append(record)

    def run(self) -> list[ResultRecord]:
        """Evaluate every selected instance not already in the results file."""
        selected = {i.id for i in self.instances}
        done = self.results.finished_ids() & selected
        todo = [inst for inst in self.instances if inst.id not in done]
        self.budget.spent = sum(r.cost_usd for r in self.results.read() if r.instance_id in selected)
        if done:
            self.echo(f"resuming: {len(done)} instances already finished, {len(todo)} to go")
        if self.settings.runner.backend == "ray":
            from csp.run.ray_backend import run_with_ray

            left = run_with_ray(self, todo)
        else:
            left = self._run_threads(todo)
        if left:
            self.echo(f"budget of ${self.budget.cap:.2f} reached (spent ${self.budget.spent:.4f}): "
                      f"{left} instances not started; re-run the same folder to continue")
        return [r for r in self.results.read() if r.instance_id in selected]

    def _run_threads(self, todo: list[Instance]) -> int:
        """Evaluate `todo` on a thread pool; returns how many were left unstarted by the budget."""
        from csp.run.progress import RunProgress

        limit = self.settings.runner.concurrency
        with RunProgress(total=len(todo), enabled=self.settings.runner.progress, label=self.label()) as progress, \
                ThreadPoolExecutor(max_workers=limit) as pool:
            pending: set[Future] = set()
            queue = list(todo)
            while queue or pending:
                while queue and len(pending) < limit and not self.budget.exhausted:
                    pending.add(pool.submit(self.evaluate, queue.pop(0)))
                if not pending:
                    break
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in finished:
                    record, transcript = future.result()
                    self.finish(record, transcript)
                    progress.advance(record, self.budget.spent)
        return len(queue)

    def label(self) -> str:
        """The progress bar's title."""
        return f"{self.task.name} · {self.method_label} · {assignment(self.role_models)}"


# Model settings that change how calls are made, not what a run measures: a resumed run may differ.
_TRANSPORT = {"api_base", "api_key_env", "timeout_s", "num_retries", "cache"}


def run_identity(settings: RunSettings) -> dict[str, Any]:
    """What must not change between a run and its resumption: task, model, method, split and seed."""
    data = settings.model_dump(mode="json", include={"task", "model", "method", "split", "seed", "roles"})
    if settings.variant != "plain":
        data["variant"] = settings.variant  # plain runs keep the identity they had before variants existed
    for model in [data["model"], *data["roles"].values()]:
        for key in _TRANSPORT:
            model.pop(key, None)
    if settings.method.program:
        # The same path may hold another program by now: the content is what the results depend on.
        try:
            data["program_sha256"] = read_program(settings.method.program)[0].sha256
        except ProgramError:
            pass  # reported when the program is loaded
    return data


def _first_difference(old: Any, new: Any, path: str = "") -> str:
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
        for record in ResultsFile(out_dir / "results.jsonl").read():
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
            raise ValueError(f"{out_dir} holds results of another run ({_first_difference(old, identity)}); "
                             "choose another hydra.run.dir")
    else:
        write_json_atomic(path, identity)


class ClosedLoop:
    """A closed-loop trial of one instance: the task's simulator asks the method for a plan each time
    the scene changes; every planner call's prediction is kept for the transcript."""

    def __init__(self, task: Task, instance: Instance, program: dspy.Module, task_config: dict[str, Any],
                 view: Any = None):
        self.task = task
        self.view = view if view is not None and view is not task else None  # a variant's renaming, if any
        self.instance = instance
        self.program = program
        self.options: dict[str, Any] = dict(task_config.get("trial") or {})
        self.plans: list[dspy.Prediction] = []
        self.result: Any = None

    def plan(self, prompt: str) -> str:
        """The planner the simulator calls: the method's answer text for this prompt."""
        question = self.view.prompt(self.instance, prompt) if self.view else prompt
        pred = self.program(question=question, problem=self.instance)
        self.plans.append(pred)
        return self.view.to_plain(pred.answer) if self.view else pred.answer

    def run(self) -> dspy.Prediction:
        """Run the trial; the prediction holds the last plan, every plan call's trace and the trial record."""
        self.result = self.task.run_trial(self.instance, self.plan, **self.options)  # type: ignore[attr-defined]
        trial = self.result.model_dump(mode="json") if hasattr(self.result, "model_dump") else dict(self.result)
        last = self.plans[-1] if self.plans else None
        trace = [{**step, "data": {**step.get("data", {}), "plan_call": i}}
                 for i, pred in enumerate(self.plans) for step in pred.trace]
        pred = dspy.Prediction(
            answer=last.answer if last else "", response_text=last.get("response_text", "") if last else "",
            program_output=last.get("program_output") if last else None, trace=trace,
            rounds=sum(int(p.get("rounds", 0)) for p in self.plans), stop_reason=trial.get("reason", ""),
            extra={"trial": {k: v for k, v in trial.items() if k not in {"log", "frames"}},
                   "trial_log": trial.get("log", []), "plan_calls": len(self.plans)})
        return pred

    def verdict(self) -> Verdict:
        """Success is the simulator's: every box truly in its bowl; cost is the actions executed."""
        trial = self.result
        if not trial.success:
            return Verdict.fail("trial_failed", trial.reason, actions=float(trial.actions_used),
                                replans=float(trial.replans))
        metrics = {"cost": float(trial.actions_used), "replans": float(trial.replans), "slips": float(trial.slips)}
        if trial.reference_cost:
            metrics["reference_cost"] = float(trial.reference_cost)
            metrics["ratio"] = trial.actions_used / trial.reference_cost
        return Verdict.ok(trial.reason or "closed-loop trial succeeded", **metrics)


def sandbox_seconds(trace: list[dict[str, Any]]) -> float:
    """Wall seconds the sandbox spent on this instance's programs (from the trace)."""
    total = 0.0
    for step in trace:
        data = step.get("data", {}) if isinstance(step, dict) else {}
        execution = data.get("execution")
        if isinstance(execution, dict):
            total += float(execution.get("wall_s") or 0.0)
    return total
