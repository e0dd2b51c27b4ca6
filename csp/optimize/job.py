"""One optimisation into its folder: measure dev, compile on train, measure dev again, keep the program.

Every call goes through the ledger (priced per role and phase) and the gate (no call starts once the
money cap is reached or a provider fault ended a call after its retries). A stop keeps what was done:
the demos bootstrapped so far, or the best program on dev the scoreboard saw, and GEPA's own
checkpoints; re-running with the same folder resumes (GEPA from its checkpoint; bootstrap and MIPRO
from the start, the calls made before answered by DSPy's cache when `model.cache` is on).
"""

from __future__ import annotations

import json
import sys
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Literal

import dspy
from dspy.adapters.chat_adapter import ChatAdapter
from pydantic import BaseModel

from csp.errors import EXIT_NOT_EVALUATED, EXIT_USAGE
from csp.faults import classify
from csp.lm import ModelConfig, build_lm, check_credentials, describe, provider_of
from csp.lm.check import check_model, check_run_models
from csp.methods import build_method, role_of
from csp.optimize.accounting import Ledger
from csp.optimize.budget import CostCap, check_priced
from csp.optimize.checkpoint import Checkpoint, DevResult, Identity
from csp.optimize.estimate import Estimate, estimate
from csp.optimize.halt import CallGate, Halt, Halted, Stop
from csp.optimize.optimizers import Built, build_optimizer, compile_kwargs, oracle_proposer
from csp.optimize.program import OnInstance, Session, evaluate, examples
from csp.optimize.report import Ending, markdown, report_json, write
from csp.optimize.scoreboard import Scoreboard
from csp.optimize.settings import OptimizeSettings
from csp.provenance import LoadedProgram, ProgramProvenance, check_program_roles, read_program, role_models
from csp.run.labels import method_label
from csp.run.results import write_json_atomic
from csp.tasks.base import Instance, Task, get_task
from csp.tasks.store import load_instances

Echo = Callable[[str], None]
ORACLE_PROPOSER = "oracle/proposer (fixed proposal; not an LLM)"
ORACLE = ModelConfig(id="oracle", provider="oracle", name="oracle")
TRACEBACK_FILE = "traceback.txt"
DRAIN_S = 30.0  # how long a stop waits for the calls in flight to end


def _stderr(line: str) -> None:
    print(line, file=sys.stderr)


class Outcome(BaseModel):
    """How the command ended: its status, exit code, the one line a stop prints, and what it kept."""

    status: Literal["finished", "stopped", "estimate"]
    exit_code: int = 0
    line: str = ""
    stop: Stop | None = None
    dev_before: float | None = None
    dev_after: float | None = None
    program: str | None = None
    text: str = ""
    estimate: Estimate | None = None


@dataclass
class Prepared:
    """Everything checked before the first call."""

    settings: OptimizeSettings
    out_dir: Path
    task: Task
    train: list[Instance]
    dev: list[Instance]
    roles: dict[str, ModelConfig]
    proposer: ModelConfig
    start: LoadedProgram | None
    program: dspy.Module
    checkpoint: Checkpoint


def prepare(settings: OptimizeSettings, out_dir: Path, *, echo: Echo = _stderr) -> Prepared:
    """Check the settings, models, prices and folder; UsageError, MissingAPIKey, ValueError... in one line."""
    run = settings.run
    task = get_task(run.task.name)
    tiers = run.tiers
    train = [i for i in load_instances(task.name, "train", per_tier=settings.train_per_tier) if not tiers or i.tier in tiers]
    dev = [i for i in load_instances(task.name, "dev", per_tier=settings.dev_per_tier) if not tiers or i.tier in tiers]
    if not train or not dev:
        raise ValueError(f"no train or dev instances of {task.name} in tiers {tiers}")
    roles = settings.model_roles()
    proposer = settings.proposer or roles["task"]
    check_credentials([*roles.values(), proposer])
    for line in check_run_models(run):  # the run's preflight: parameters, names, prices
        echo(line)
    if settings.proposer is not None:
        for line in check_model(settings.proposer, key=f"optimize.proposer={settings.proposer.id}: "):
            echo(line)
    proposing = settings.optimizer.name != "bootstrap"
    check_priced(settings.options.max_cost_usd, {**roles, **({"proposer": proposer} if proposing else {})})
    start = read_program(run.method.program)[0] if run.method.program else None
    if start:  # a starting program obeys the rule a run's program does
        check_program_roles(start, role_models(roles), allow=run.method.allow_oracle_program)
    program = build_method(run.method.params(), task)
    models = {role: f"{c.id}={c.name}" for role, c in roles.items()}
    if proposing:
        models["proposer"] = f"{proposer.id}={proposer.name}"
    identity = Identity(task=task.name, method=run.method.params(), optimizer=settings.optimizer.model_dump(),
                        models=models, train_ids=[i.id for i in train], dev_ids=[i.id for i in dev],
                        variant=run.variant, seed=run.seed)
    checkpoint = Checkpoint.open(out_dir, identity)
    return Prepared(settings, out_dir, task, train, dev, roles, proposer, start, program, checkpoint)


@dataclass
class Wired:
    """The LMs, optimiser and shared state of one attempt, built before its first call."""

    lms: dict[str, dspy.LM]
    proposer_label: str
    halt: Halt
    session: Session
    built: Built
    estimate: Estimate


@dataclass
class Stages:
    """What the attempt measured and compiled before it ended (normally or by a stop)."""

    before: DevResult | None = None
    after: DevResult | None = None
    compiled: dspy.Module | None = None


def optimise(p: Prepared, *, echo: Echo = _stderr) -> Outcome:
    """Run (or resume) the optimisation the folder holds; never raises for a provider fault or the cap."""
    s = p.settings
    if p.checkpoint.progress.status == "finished":
        echo(f"{p.out_dir} holds a finished optimisation; nothing to do (use another hydra.run.dir to start again)")
        report = json.loads((p.out_dir / "optimize.json").read_text())
        return Outcome(status="finished", dev_before=report["dev_before"], dev_after=report["dev_after"],
                       program=report["program"], text=(p.out_dir / "optimize.md").read_text())
    w = _wire(p)
    echo(w.estimate.line())
    if s.options.estimate:
        return Outcome(status="estimate", estimate=w.estimate, line=w.estimate.line())
    cap = CostCap(s.options.max_cost_usd, w.halt, spent_before=p.checkpoint.progress.spent())
    if w.halt.stop is not None:
        line = (f"stopped: the budget of ${cap.cap:.4f} was spent by earlier attempts (${cap.spent:.4f}); raise "
                f"optimize.max_cost_usd and re-run with hydra.run.dir={p.out_dir} to continue")
        echo(line)
        return Outcome(status="stopped", stop=w.halt.stop, line=line, estimate=w.estimate)
    echo(f"optimising {s.run.method.name} on {p.task.name}: {len(p.train)} train, {len(p.dev)} dev instances, "
         f"optimizer {s.optimizer.name}, model {s.run.model.id} ({describe(s.run.model)}), proposer {w.proposer_label} "
         f"-> {p.out_dir}")
    ledger = Ledger(optimizer=s.optimizer.name, dev_ids={i.id for i in p.dev}, cap=cap, halt=w.halt)
    attempt = p.checkpoint.begin()
    started = time.perf_counter()
    stages = _run_stages(p, w, ledger)
    # The optimiser's other threads may still be finishing calls that started before the stop: they
    # are counted before the usage is written (at most the calls that were in flight).
    uncounted = ledger.drain(DRAIN_S) if w.halt.stop is not None else 0
    attempt.usage, attempt.seconds, attempt.ended = ledger.table, time.perf_counter() - started, datetime.now(UTC)
    stop = w.halt.stop
    attempt.status, attempt.stop = ("stopped", stop) if stop else ("finished", None)
    p.checkpoint.save()
    w.session.scoreboard.save(p.out_dir)
    if w.built.stop_rule is not None and w.built.stop_rule.stopped_by_rule:
        echo("gepa stopped early: a candidate scored perfect on every train instance (nothing left to reflect on)")
    return _conclude(p, w, stages, stop, uncounted)


def _wire(p: Prepared) -> Wired:
    """Each role's LM, the proposer, the halt latch, the scoreboard, the optimiser, and the estimate."""
    s = p.settings
    lms = {role: build_lm(c, task=p.task, instances=p.train + p.dev) for role, c in p.roles.items()}
    for role, lm in lms.items():
        lm.role = role  # the ledger's role, and the role named in a fault
    proposer_lm, proposer_label, proposer_config = _proposer(s, p)
    for name, predictor in p.program.named_predictors():
        predictor.lm = lms[role_of(p.program, name)]
    halt = Halt()
    session = Session(p.task, halt, Scoreboard.load(p.out_dir))
    built = build_optimizer(s.optimizer, p.task, lms["task"], proposer_lm, int(s.run.runner.concurrency), p.out_dir)
    roles_of: dict[str, str] = {name: role_of(p.program, name) for name, _ in p.program.named_predictors()}
    guess = estimate(s.optimizer, built.optimizer, p.program, roles_of, p.roles, proposer_config,
                     [p.task.prompt(i) for i in p.train + p.dev], len(p.train), len(p.dev),
                     reply_tokens=s.options.reply_tokens, max_rounds=s.run.method.params().get("max_rounds"))
    return Wired(lms, proposer_label, halt, session, built, guess)


def _run_stages(p: Prepared, w: Wired, ledger: Ledger) -> Stages:
    """Dev before (unless an earlier attempt measured it), compilation, dev after; a stop ends them early."""
    s, threads = p.settings, int(p.settings.run.runner.concurrency)
    wrapped = OnInstance(p.program, w.session)
    devset = examples(p.task, p.dev)
    stages = Stages(before=p.checkpoint.progress.before)
    with dspy.context(lm=w.lms["task"], adapter=ChatAdapter(), callbacks=[CallGate(w.halt), ledger]):
        try:
            if stages.before is None:
                stages.before = evaluate(wrapped, devset, p.task, threads)
                p.checkpoint.progress.before = stages.before
                p.checkpoint.save()
            ledger.stage = "compile"
            stages.compiled = w.built.optimizer.compile(wrapped, trainset=examples(p.task, p.train),
                                                        **compile_kwargs(s.optimizer, p.task, p.dev))
            if w.halt.stop is None:
                _serve(stages.compiled, w.lms)
                ledger.stage = "dev_after"
                stages.after = evaluate(stages.compiled, devset, p.task, threads)
        except Halted:
            pass
        except Exception as exc:
            # A failure after a stop is the stop's doing (the latch keeps the first reason). Any other ends
            # the optimisation too, in one line: a model fault the optimiser gave up on, or an error of the
            # harness, whose traceback is kept in the folder.
            w.halt.fault(classify(exc))
            (p.out_dir / TRACEBACK_FILE).write_text(traceback.format_exc())
    return stages


def _conclude(p: Prepared, w: Wired, stages: Stages, stop: Stop | None, uncounted: int) -> Outcome:
    """Keep the program (the compiled one, or after a stop what was done), write the reports, say how it ended."""
    kept, kept_what = _kept(p, w.session, stages.compiled, stop)
    after = stages.after
    if stop is not None and kept is not None and stages.compiled is None:
        after = _best_result(w.session, p)  # measured on dev while it was compiled
    before = stages.before
    provenance = _provenance(p, w.proposer_label, before, after)
    path = _write_program(p.out_dir, kept, provenance, stop) if kept is not None else None
    ending = _ending(p, stop, kept_what, path, uncounted)
    progress, usage = p.checkpoint.progress, p.checkpoint.progress.usage()
    text = markdown(provenance, n_train=len(p.train), n_dev=len(p.dev), before=before.success if before else None,
                    after=after.success if after else None, seconds=progress.seconds(), program_path=path,
                    ending=ending, progress=progress, usage=usage, estimate=w.estimate)
    write(p.out_dir, text, report_json(settings=p.settings, provenance=provenance, train=[i.id for i in p.train],
                                       dev=[i.id for i in p.dev], before=before, after=after, program_path=path,
                                       seconds=progress.seconds(), ending=ending, progress=progress, usage=usage,
                                       estimate=w.estimate))
    # The run command's codes: 2 when every further call would fail the same way, 3 when resuming can finish it.
    code = 0 if stop is None or stop.reason == "budget" else EXIT_USAGE if stop.fatal else EXIT_NOT_EVALUATED
    return Outcome(status="stopped" if stop else "finished", exit_code=code, line=ending.line(), stop=stop,
                   dev_before=before.success if before else None, dev_after=after.success if after else None,
                   program=str(path) if path else None, text=text, estimate=w.estimate)


def _proposer(s: OptimizeSettings, p: Prepared) -> tuple[dspy.LM, str, ModelConfig]:
    """The LM that proposes instructions (MIPRO) or reflects (GEPA), how provenance names it, and the config
    that prices it: the `optimize.proposer` model, else the task model; the oracle, which cannot write
    prompts, gets a proposer with one fixed, neutral proposal."""
    if s.optimizer.name == "bootstrap":
        lm, label, config = oracle_proposer(), "none", ORACLE  # never called: bootstrap proposes nothing
    elif provider_of(p.proposer).answers_from_reference:
        lm, label, config = oracle_proposer(), ORACLE_PROPOSER, ORACLE
    else:
        lm, label, config = build_lm(p.proposer, task=p.task, instances=p.train + p.dev), p.proposer.id, p.proposer
    lm.role = "proposer"
    return lm, label, config


def _serve(compiled: dspy.Module, lms: dict[str, dspy.LM]) -> None:
    """Give each predictor of the compiled program its role's LM again: BootstrapFewShot's student is a
    reset copy, whose predictors would all fall back to the task model."""
    inner = compiled.program if isinstance(compiled, OnInstance) else compiled
    for name, predictor in inner.named_predictors():
        predictor.lm = lms[role_of(inner, name)]


def _kept(p: Prepared, session: Session, compiled: dspy.Module | None, stop: Stop | None
          ) -> tuple[dspy.Module | None, str]:
    """The program to write and what it is: the compiled one, the demos bootstrapped before a stop, or
    the best program on dev found so far."""
    if compiled is not None:
        inner = compiled.program if isinstance(compiled, OnInstance) else compiled
        if stop is None:
            return inner, ""
        made = ("the demos bootstrapped before the stop" if p.settings.optimizer.name == "bootstrap"
                else "the program compiled before the stop")
        return inner, f"{made} (dev not measured)"
    best = session.scoreboard.best([i.id for i in p.dev])
    if best is None:
        return None, "nothing to keep yet (no program answered the whole dev set)"
    program = build_method(p.settings.run.method.params(), p.task)
    program.load_state(best.state)
    return program, f"the best program found so far (dev {100 * best.dev_success:.1f}%)"


def _best_result(session: Session, p: Prepared) -> DevResult | None:
    best = session.scoreboard.best([i.id for i in p.dev])
    return DevResult(success=best.dev_success, rows=best.rows) if best else None


def _provenance(p: Prepared, proposer_label: str, before: DevResult | None, after: DevResult | None
                ) -> ProgramProvenance:
    run = p.settings.run
    return ProgramProvenance(
        task=p.task.name, method=method_label(run.method.params(), program_tag=p.start.tag if p.start else None),
        split="train", dev_split="dev", train_ids=[i.id for i in p.train], dev_ids=[i.id for i in p.dev],
        roles=role_models(p.roles), proposer=proposer_label, optimizer=p.settings.optimizer.name,
        optimizer_config=p.settings.optimizer.model_dump(), created=datetime.now(UTC),
        dev_before=before.success if before else None, dev_after=after.success if after else None,
        started_from=p.start)


def _write_program(out_dir: Path, program: dspy.Module, provenance: ProgramProvenance, stop: Stop | None) -> Path:
    """program.json: DSPy's state of the program, its provenance, and the stop when one ended the optimisation."""
    path = out_dir / "program.json"
    # Saved without LMs: the program is independent of the model, and no client settings (keys)
    # can reach the file; a later run sets each role's LM again.
    portable = program.deepcopy()
    for _name, predictor in portable.named_predictors():
        predictor.lm = None
    portable.save(str(path))
    state = json.loads(path.read_text())
    state["provenance"] = provenance.model_dump(mode="json")
    if stop is not None:
        state["stopped"] = {"reason": stop.reason, "line": stop.line()}
    write_json_atomic(path, state)
    return path


def _ending(p: Prepared, stop: Stop | None, kept: str, path: Path | None, uncounted: int) -> Ending:
    if stop is None:
        return Ending(status="finished")
    where = f"kept {kept}" + (f" in {path}" if path else "")
    if uncounted:
        where += f" ({uncounted} calls still in flight after {DRAIN_S:.0f} s are not counted)"
    if stop.fault is not None and stop.fault.reason == "harness_error":
        where += f"; traceback in {p.out_dir / TRACEBACK_FILE}"
    if stop.reason == "budget":
        resume = f"raise optimize.max_cost_usd and re-run with hydra.run.dir={p.out_dir} to continue"
    elif stop.fatal:
        resume = f"fix it, then re-run with hydra.run.dir={p.out_dir} to continue"
    else:
        resume = f"re-run with hydra.run.dir={p.out_dir} to resume"
    if p.settings.optimizer.name == "gepa" and (p.out_dir / "gepa").exists():
        resume += " (GEPA resumes from its checkpoint in gepa/)"
    return Ending(status="stopped", stop=stop, kept=where if not kept.startswith("nothing") else kept, resume=resume)


__all__ = ["Built", "Outcome", "Prepared", "optimise", "prepare"]
