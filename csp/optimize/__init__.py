"""`python -m csp.optimize +task=... model=... optimizer=bootstrap|mipro|gepa`: compile a method's DSPy
program against the task's validator on the `train` split, measure it on `dev` before and after,
and save the compiled program (DSPy JSON) with a before/after table in the run folder.

Load the result in any later run or sweep with `method.program=PATH/program.json`.
"""

from __future__ import annotations

import json
import sys
import time
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import dspy
from dspy.adapters.chat_adapter import ChatAdapter
from pydantic import BaseModel, ConfigDict, Field

from csp.context import evaluating
from csp.errors import UsageError
from csp.tasks.base import Instance, Scoring, Task

OPTIMIZERS = ("bootstrap", "mipro", "gepa")


class OptimizerConfig(BaseModel):
    """A `conf/optimizer` entry: the DSPy optimiser, its constructor parameters and extra `compile` arguments."""

    model_config = ConfigDict(extra="allow")  # the optimiser's own constructor parameters

    name: str
    compile: dict[str, Any] = Field(default_factory=dict, description="extra arguments of the optimiser's compile")

    def params(self) -> dict[str, Any]:
        """The optimiser's constructor parameters."""
        return dict(self.model_extra or {})


def examples(task: Task, instances: list[Instance]) -> list[dspy.Example]:
    """DSPy examples whose inputs are the question and the instance the validator needs."""
    return [dspy.Example(question=task.prompt(inst), problem=inst, instance_id=inst.id).with_inputs("question", "problem")
            for inst in instances]


class OnInstance(dspy.Module):
    """A program called as a run calls it: with its instance marked as the one under evaluation (csp.context),
    so whatever looks the instance up (the oracle) finds it while DSPy evaluates and compiles on other threads."""

    def __init__(self, program: dspy.Module):
        super().__init__()
        self.program = program

    def forward(self, question: str, problem: Instance) -> Any:
        with evaluating(problem):
            return self.program(question=question, problem=problem)


def success_metric(task: Task):
    """Metric for Bootstrap/MIPRO: the validator's strict verdict on the returned answer."""

    def metric(example: dspy.Example, pred: dspy.Prediction, trace: Any = None) -> bool:
        return task.check(example.problem, pred.answer, Scoring.STRICT).valid

    return metric


def feedback_metric(task: Task):
    """Metric for GEPA: the score plus the validator's message as textual feedback."""

    def metric(gold: dspy.Example, pred: dspy.Prediction, trace: Any = None, pred_name: str | None = None,
               pred_trace: Any = None) -> dspy.Prediction:
        verdict = task.check(gold.problem, pred.answer, Scoring.STRICT)
        feedback = "The plan is valid." if verdict.valid else f"{verdict.code}: {verdict.message}"
        return dspy.Prediction(score=float(verdict.valid), feedback=feedback)

    return metric


def build_optimizer(config: OptimizerConfig, task: Task, proposer: dspy.LM, threads: int) -> Any:
    """The DSPy optimiser the `optimizer/` config names, with the validator as its metric."""
    name = config.name
    params = config.params()
    if name == "bootstrap":
        return dspy.BootstrapFewShot(metric=success_metric(task), **params)
    if name == "mipro":
        return dspy.MIPROv2(metric=success_metric(task), prompt_model=proposer, num_threads=threads, **params)
    if name == "gepa":
        return dspy.GEPA(metric=feedback_metric(task), reflection_lm=proposer, num_threads=threads, **params)
    raise UsageError(f"unknown optimizer {name!r}; choose one of: {', '.join(OPTIMIZERS)}")


def evaluate(program: dspy.Module, devset: list[dspy.Example], task: Task, threads: int) -> tuple[float, list[dict]]:
    """Strict success on the dev set, with each instance's verdict and answer."""
    result = dspy.Evaluate(devset=devset, metric=success_metric(task), num_threads=threads,
                           display_progress=True, provide_traceback=False)(program)
    rows = []
    for example, pred, _score in result.results:
        answer = getattr(pred, "answer", "") or ""
        verdict = task.check(example.problem, answer, Scoring.STRICT)
        rows.append({"instance_id": example.instance_id, "valid": verdict.valid, "code": verdict.code,
                     "answer": answer})
    rows.sort(key=lambda r: r["instance_id"])
    return (sum(r["valid"] for r in rows) / len(rows) if rows else 0.0), rows


def run(cfg: Any) -> float:
    """The Hydra job of `python -m csp.optimize`."""
    from hydra.core.hydra_config import HydraConfig
    from omegaconf import OmegaConf

    from csp.lm import ROLES, MissingAPIKey, ModelConfig, build_lm, check_credentials
    from csp.lm_check import check_run_models
    from csp.methods import build_method, role_of
    from csp.methods.base import method_label
    from csp.provenance import ProgramProvenance, check_program_roles, read_program, role_models
    from csp.run.compose import settings_from
    from csp.run.results import write_json_atomic
    from csp.tasks.base import get_task
    from csp.tasks.store import SpecError, load_instances

    out_dir = Path(HydraConfig.get().runtime.output_dir)
    optimizer_cfg = OptimizerConfig.model_validate(OmegaConf.to_container(cfg.optimizer, resolve=True))
    train_n, dev_n = int(cfg.train_per_tier), int(cfg.dev_per_tier)
    tiers = list(cfg.tiers) if cfg.tiers else None
    threads = int(cfg.runner.concurrency)
    base = OmegaConf.masked_copy(cfg, [k for k in cfg if k not in {"optimizer", "train_per_tier", "dev_per_tier"}])
    try:
        settings = settings_from(base)
        task = get_task(settings.task.name)
        train = [i for i in load_instances(task.name, "train", per_tier=train_n) if not tiers or i.tier in tiers]
        dev = [i for i in load_instances(task.name, "dev", per_tier=dev_n) if not tiers or i.tier in tiers]
        roles: dict[str, ModelConfig] = {role: settings.roles.get(role, settings.model) for role in ROLES}
        check_credentials(list(roles.values()))
        for line in check_run_models(settings):  # the run's preflight: parameters, names, prices
            print(line, file=sys.stderr)
        start = read_program(settings.method.program)[0] if settings.method.program else None
        if start:  # a starting program obeys the rule a run's program does
            check_program_roles(start, role_models(roles), allow=settings.method.allow_oracle_program)
        program = build_method(settings.method.params(), task)
    except (UsageError, MissingAPIKey, SpecError, ValueError, KeyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        raise SystemExit(2) from None
    lms = {role: build_lm(c, task=task, instances=train + dev) for role, c in roles.items()}
    proposer = _proposer_lm(roles["task"].is_oracle, lms["task"])
    for name, predictor in program.named_predictors():
        predictor.lm = lms[role_of(program, name)]
    print(f"optimising {settings.method.name} on {task.name}: {len(train)} train, {len(dev)} dev instances, "
          f"optimizer {optimizer_cfg.name}, model {settings.model.id}", file=sys.stderr)
    with dspy.context(lm=lms["task"], adapter=ChatAdapter()):
        started = time.perf_counter()
        before, before_rows = evaluate(OnInstance(program), examples(task, dev), task, threads)
        optimizer = build_optimizer(optimizer_cfg, task, proposer, threads)
        compiled = optimizer.compile(OnInstance(program), trainset=examples(task, train),
                                     **_compile_kwargs(optimizer_cfg, task, dev))
        after, after_rows = evaluate(compiled, examples(task, dev), task, threads)
        seconds = time.perf_counter() - started
    path = out_dir / "program.json"
    # Saved without LMs: the program is independent of the model, and no client settings (keys)
    # can reach the file; a later run sets each role's LM again. Saved unwrapped: a run loads it into the method.
    portable = compiled.program.deepcopy()
    for _name, predictor in portable.named_predictors():
        predictor.lm = None
    portable.save(str(path))
    provenance = ProgramProvenance(
        task=task.name, method=method_label(settings.method.params(), program_tag=start.tag if start else None),
        split="train", dev_split="dev",
        train_ids=[i.id for i in train], dev_ids=[i.id for i in dev], roles=role_models(roles),
        proposer=("none" if optimizer_cfg.name == "bootstrap" else
                  "oracle/proposer (fixed proposal)" if proposer is not lms["task"] else roles["task"].id),
        optimizer=optimizer_cfg.name, optimizer_config=optimizer_cfg.model_dump(), created=datetime.now(UTC),
        dev_before=before, dev_after=after, started_from=start)
    state = json.loads(path.read_text())
    state["provenance"] = provenance.model_dump(mode="json")
    write_json_atomic(path, state)
    table = _table(provenance, optimizer_cfg.name, len(train), len(dev), before, after, seconds, path)
    (out_dir / "optimize.md").write_text(table)
    (out_dir / "optimize.json").write_text(json.dumps({
        "task": task.name, "method": settings.method.name, "model": settings.model.id,
        "is_oracle": bool(provenance.oracle_roles), "roles": provenance.model_dump(mode="json")["roles"],
        "optimizer": optimizer_cfg.model_dump(), "train": [i.id for i in train],
        "dev": [i.id for i in dev], "dev_before": before, "dev_after": after, "before": before_rows,
        "after": after_rows, "program": str(path), "seconds": seconds}, indent=1))
    print(table)
    return after


def _compile_kwargs(optimizer_cfg: OptimizerConfig, task: Task, dev: list[Instance]) -> dict[str, Any]:
    """Arguments of `compile`: the config's `compile:` section, and the dev set as validation set."""
    kwargs = dict(optimizer_cfg.compile)
    if optimizer_cfg.name == "gepa":
        kwargs["valset"] = examples(task, dev)
    if optimizer_cfg.name == "mipro":
        kwargs.update(valset=examples(task, dev), requires_permission_to_run=False)
        kwargs.setdefault("minibatch_size", min(35, len(dev)))  # MIPRO refuses batches above the dev size
    return kwargs


def _proposer_lm(task_is_oracle: bool, task_lm: dspy.LM) -> dspy.LM:
    """The LM that proposes instructions (MIPRO) or reflects (GEPA): the task model, except for
    the oracle, which cannot write prompts; it then gets a proposer with one fixed, neutral proposal."""
    if not task_is_oracle:
        return task_lm
    from csp.oracle.proposer import FixedProposalEngine

    return dspy.LM("oracle/proposer", engine=FixedProposalEngine(), cache=False, num_retries=0)


def _table(provenance: Any, optimizer: str, n_train: int, n_dev: int, before: float, after: float, seconds: float,
           path: Path) -> str:
    from csp.provenance import assignment

    oracles = provenance.oracle_roles
    oracle_note = (f"\nOracle roles: **{', '.join(oracles)}** (the reference solver; not an LLM result — scores are "
                   "trivially high, the run checks the plumbing; the program's demos come from the reference "
                   "solver and a run of real models refuses it unless method.allow_oracle_program=true).\n"
                   if oracles else "")
    return (f"# Prompt optimisation: {provenance.task} · {provenance.method} · {assignment(provenance.roles)}\n"
            f"{oracle_note}\n"
            f"| optimizer | train | dev | dev success before | dev success after | seconds |\n"
            f"|---|---:|---:|---:|---:|---:|\n"
            f"| {optimizer} | {n_train} | {n_dev} | {100 * before:.1f}% | {100 * after:.1f}% | {seconds:.1f} |\n\n"
            f"Compiled program: `{path}` (load it with `method.program={path}`)\n")

