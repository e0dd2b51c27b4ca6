"""One instance's evaluation: the method on the question, its verdicts, its usage, its transcript.

Each instance runs with its own copy of the program and of every role's LM, so histories, usage
and transcripts never mix between instances evaluated side by side.
"""

from __future__ import annotations

import logging
import time
import traceback
from contextlib import AbstractContextManager, nullcontext
from dataclasses import dataclass
from datetime import UTC, datetime

import dspy
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.callback import BaseCallback
from pydantic import BaseModel

from csp import sandbox
from csp.context import evaluating
from csp.errors import UsageError
from csp.faults import Fault, classify, tracking_calls
from csp.lm import (
    ROLES,
    ModelConfig,
    build_lm,
    call_settings,
    check_credentials,
    keep_litellm_offline,
    provider_of,
    usage_of,
)
from csp.methods import MethodResult, build_method, role_of
from csp.methods.result import recording
from csp.oracle.shortfall import why_unsolved
from csp.provenance import LoadedProgram, ProgramError, check_program_roles, read_program, role_models
from csp.published.paper.reading import load_token_count
from csp.run.closed_loop import ClosedLoop
from csp.run.labels import method_label
from csp.run.limits import CallTimer
from csp.run.reading import paper_verdict, sandbox_seconds
from csp.run.results import ResultRecord
from csp.run.selection import select
from csp.run.settings import RunSettings
from csp.run.transcript import InstanceTranscript, LMCall
from csp.tasks.base import (
    ClosedLoopTask,
    ConfigurableTask,
    Instance,
    Scoring,
    StepwiseTask,
    Task,
    Verdict,
    get_task,
)
from csp.tasks.store import benchmark_id, load_instances
from csp.variants import VariantTask, view_of

log = logging.getLogger(__name__)


class InstanceOutcome(BaseModel):
    """What one instance's evaluation hands to the run: its results line and its transcript."""

    record: ResultRecord
    transcript: InstanceTranscript


@dataclass
class MethodRun:
    """What the method left on one instance: its result (partial after a fault), the fault, the closed-loop trial."""

    result: MethodResult
    fault: Fault | None = None
    error_trace: str | None = None
    trial: ClosedLoop | None = None


class Evaluator:
    """The per-instance half of a run: the task, its instances, the program and each role's LM.

    Built from the settings alone, so a Ray worker rebuilds it rather than receiving the oracle's
    custom engine or a compiled program over the wire.
    """

    def __init__(self, settings: RunSettings, *, callbacks: list[BaseCallback] | None = None):
        keep_litellm_offline()  # whatever loads LiteLLM during the run (LMs, paper token counts) stays offline
        self.settings = settings
        self.task = get_task(settings.task.name)
        # Options of conf/task that change the question (e.g. pddl_in_prompt) are applied by tasks that
        # take them, and recorded with every result of such a task.
        configurable = isinstance(self.task, ConfigurableTask)
        self.task_options = dict(settings.task.model_extra or {}) if configurable else {}
        if isinstance(self.task, ConfigurableTask) and self.task_options:
            self.task = self.task.configure(**self.task_options)
        self.all_instances = load_instances(settings.task.name, settings.split)
        self.benchmark = benchmark_id(settings.task.name, self.all_instances)
        self.instances = select(self.all_instances, n=settings.n, tiers=settings.tiers, ids=settings.ids)
        # A closed-loop task's `task.trial` options, checked before the first trial rather than failing each one.
        self.trial_options: BaseModel | None = None
        if isinstance(self.task, ClosedLoopTask):
            trial = (settings.task.model_extra or {}).get("trial") or {}
            self.trial_options = self.task.trial_options_model.model_validate(trial)
        self.roles: dict[str, ModelConfig] = {role: settings.roles.get(role, settings.model) for role in ROLES}
        check_credentials(list(self.roles.values()))
        self.role_models = role_models(self.roles)
        self.loaded_program = self._read_program()
        self.program = build_method(settings.method.params(), self.task)
        if settings.variant != "plain" and getattr(self.program, "STEPWISE", False):
            # Refused here rather than failing every instance: the step-wise interface is never renamed.
            raise UsageError(f"method {settings.method.name} plans step by step through the task's own action "
                             f"texts, which variant={settings.variant} does not rename; run it with variant=plain")
        self.method_label = method_label(settings.method.params(),
                                         program_tag=self.loaded_program.tag if self.loaded_program else None)
        # The run's own bound on programs running at once (runner.sandbox_concurrency); None: the process's.
        slots = settings.runner.sandbox_concurrency
        self.sandbox_pool = sandbox.SlotPool(slots) if slots else None
        # A mode that leaves the harness open is refused here, in one line, unless opted into by name.
        sandbox.allow_unsafe_mode(settings.sandbox.allow_unsafe_mode)
        sandbox.checked_mode()
        self.timer = CallTimer()
        self.callbacks: list[BaseCallback] = [self.timer, *(callbacks or [])]
        self._base_lms = {role: build_lm(cfg, task=self.task, instances=self.all_instances,
                                         variant=settings.variant)
                          for role, cfg in self.roles.items()}
        # LiteLLM loads lazily: the module at the first call, more modules at its first completion.
        # Loading both here, once per model, spares every worker thread from queueing on those imports
        # (seconds per instance of the first wave on a busy machine) when the run starts.
        # What every instance would otherwise load at its first use, loaded once per process before the first
        # instance, with the seconds each took (the run's start line shows them apart from any instance's time).
        self.loaded_s: dict[str, float] = {}
        warming = {lm.model: (provider_of(self.roles[role]), lm) for role, lm in self._base_lms.items()}
        for provider, lm in warming.values():
            t0 = time.perf_counter()
            loaded = provider.warm(lm)
            if loaded is not None:
                self.loaded_s[loaded] = time.perf_counter() - t0
        if self.task.offers.paper_reading is not None:  # its too-long rule counts tokens
            self.loaded_s["paper token count"] = load_token_count()

    @property
    def model_label(self) -> str:
        return self.settings.model.id

    @property
    def is_oracle(self) -> bool:
        """An oracle run: any role (task, check or steer) is answered by the reference solver."""
        return any(provider_of(cfg).answers_from_reference for cfg in self.roles.values())

    def _read_program(self) -> LoadedProgram | None:
        """The compiled program the config names; refused when made with the oracle for a run of real models."""
        if not self.settings.method.program:
            return None
        loaded, _state = read_program(self.settings.method.program)
        made_for = loaded.provenance.task if loaded.provenance else None
        if made_for is not None and made_for != self.settings.task.name:
            # Its demos and instructions speak of another task's problems: loading it would mislabel a run.
            raise ProgramError(f"method.program: {loaded.path} was compiled for task {made_for}, this run is "
                               f"{self.settings.task.name}: compile one for it with python -m csp.optimize "
                               f"+task={self.settings.task.name}")
        check_program_roles(loaded, self.role_models, allow=self.settings.method.allow_oracle_program)
        return loaded

    def instance(self, instance_id: str) -> Instance:
        """A selected instance by id."""
        return next(inst for inst in self.instances if inst.id == instance_id)

    def _instance_lms(self) -> dict[str, dspy.LM]:
        """A fresh copy of every role's LM, with the run's callbacks, for one instance."""
        extra = {"rollout_id": self.settings.seed} if self.settings.seed else {}
        lms = {}
        for role, base in self._base_lms.items():
            lm = base.copy(**extra)
            lm.callbacks = list(self.callbacks)
            lm.role = role  # named in the faults its calls raise
            lms[role] = lm
        return lms

    def _program_for(self, view: Task | VariantTask, lms: dict[str, dspy.LM]) -> dspy.Module:
        """A copy of the program for one instance, each predictor served by its role's LM."""
        program = self.program.deepcopy()
        if view is not self.task and hasattr(program, "task"):
            program.task = view  # methods choose between program output and text by parsing with it
        for name, predictor in program.named_predictors():
            predictor.lm = lms[role_of(program, name)]
        return program

    def _sandbox_bound(self) -> AbstractContextManager[object]:
        """The run's own bound on programs at once, for one instance's evaluation (unset: the process's)."""
        return sandbox.bounded_by(self.sandbox_pool) if self.sandbox_pool else nullcontext()

    def _run_method(self, instance: Instance, view: Task | VariantTask, question: str, program: dspy.Module,
                    lms: dict[str, dspy.LM]) -> MethodRun:
        """The method on one instance; a fault ends it with every step done so far kept."""
        trial: ClosedLoop | None = None
        with recording() as opened, tracking_calls():
            try:
                with dspy.context(lm=lms["task"], adapter=ChatAdapter()), evaluating(instance), self._sandbox_bound():
                    if isinstance(self.task, ClosedLoopTask) and self.trial_options is not None:
                        trial = ClosedLoop(self.task, instance, program, self.trial_options, view=view)
                        return MethodRun(result=trial.run(), trial=trial)
                    return MethodRun(result=program(question=question, problem=instance))
            except Exception as exc:  # recorded, never fatal: the run goes on with the next instance
                fault = classify(exc)
                log.info("instance %s: %s fault (%s): %s", instance.id, fault.kind, fault.reason, fault.message)
                # The transcript keeps where it failed (the innermost frames: a RecursionError has a thousand),
                # and every step done before the fault, with the fault as the last one.
                return MethodRun(result=MethodResult.partial(opened, fault), fault=fault,
                                 error_trace=traceback.format_exc(limit=-20)[-20000:])

    def evaluate(self, instance: Instance) -> InstanceOutcome:
        """Run the method on one instance; LM faults become a failed record with their reason."""
        started = time.perf_counter()
        timing: dict[str, float] = {}
        t0 = time.perf_counter()
        # The variant's view renames the prompt and maps answers back before any rule runs.
        view = view_of(self.task, instance, self.settings.variant)
        question = view.prompt(instance)
        timing["prompt_s"] = time.perf_counter() - t0
        lms = self._instance_lms()
        program = self._program_for(view, lms)
        self.timer.take()
        t0 = time.perf_counter()
        run = self._run_method(instance, view, question, program, lms)
        pred, fault, trial = run.result, run.fault, run.trial
        timing["method_s"] = time.perf_counter() - t0
        timing["lm_s"] = self.timer.take()
        timing["sandbox_s"] = sandbox_seconds(pred)
        t0 = time.perf_counter()
        if fault is not None:
            # A fault is never a verdict of the plan: the instance fails by its reason, and an infrastructure
            # fault is not counted as evaluated at all (csp.run.results).
            strict = paper = Verdict.fail(fault.reason, fault.message)
        elif trial is not None:
            strict = paper = trial.verdict()
        else:
            strict = view.check(instance, pred.answer, Scoring.STRICT)
            paper = paper_verdict(view, instance, pred)
        timing["validate_s"] = time.perf_counter() - t0
        unsolved = None
        if self.is_oracle and fault is None and trial is None and not strict.valid and \
                getattr(self.program, "STEPWISE", False) and isinstance(self.task, StepwiseTask):
            # Whether the limit made the instance impossible step-wise: for the results, never for the method.
            unsolved = why_unsolved(self.task, instance, int(getattr(self.program, "max_steps", self.task.step_limit)))
        calls = [LMCall.of(role, entry) for role, lm in lms.items() for entry in lm.history]
        usage = usage_of([e for lm in lms.values() for e in lm.history])
        record = ResultRecord(
            instance_id=instance.id, task=self.task.name, tier=instance.tier, split=self.settings.split,
            source=instance.origin(), variant=self.settings.variant,
            method=self.settings.method.name, model=self.model_label, is_oracle=self.is_oracle,
            roles=self.role_models, method_label=self.method_label, program=self.loaded_program,
            finished_at=datetime.now(UTC),
            strict=strict, paper=paper, success_strict=strict.valid, success_paper=paper.valid,
            ratio=strict.metrics.get("ratio"), rounds=pred.rounds, stop_reason=pred.stop_reason, lm_calls=usage.calls,
            tokens_in=usage.tokens_in, tokens_out=usage.tokens_out, cost_usd=usage.cost_usd,
            cached_calls=usage.cached_calls, cached_tokens_in=usage.cached_tokens_in,
            cached_tokens_out=usage.cached_tokens_out, cached_cost_usd=usage.cached_cost_usd,
            call_settings={role: call_settings(self.roles[role], lm) for role, lm in lms.items()},
            seconds=0.0, timing=timing, error=fault.message if fault else None, fault=fault,
            benchmark_version=self.benchmark.version, instances_hash=self.benchmark.instances_hash,
            isolation=sandbox.isolation_label(),
            unsolved=unsolved, extra={**pred.extra,
                   **({"task_options": self.task_options} if self.task_options else {})})
        transcript = InstanceTranscript(
            instance_id=instance.id, task=self.task.name, method=self.settings.method.name,
            model=self.model_label, is_oracle=self.is_oracle, method_label=self.method_label,
            roles=self.role_models, prompt=question, variant=self.settings.variant,
            answer=pred.answer or None, program_output=pred.program_output, response_text=pred.response_text or None,
            trace=pred.trace, calls=calls, strict=strict, paper=paper, error=fault.message if fault else None,
            fault=fault, error_trace=run.error_trace)
        record.seconds = time.perf_counter() - started
        return InstanceOutcome(record=record, transcript=transcript)
