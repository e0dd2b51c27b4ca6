"""The DSPy optimiser a `conf/optimizer` entry names, wired to the validator, the proposer model, the run
folder (GEPA's checkpoints) and the early-stop rules."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import dspy

from csp.errors import UsageError
from csp.optimize.gepa_stop import PerfectTrainStop
from csp.optimize.halt import Halted
from csp.optimize.program import examples, feedback_metric, success_metric
from csp.optimize.settings import OPTIMIZERS, OptimizerConfig
from csp.tasks.base import Instance, Task

GEPA_LOG_DIR = "gepa"
MAX_ERRORS = 1_000_000  # GEPA's own checkpoint folder inside the run folder: the same command resumes from it


class StoppableBootstrap(dspy.BootstrapFewShot):
    """BootstrapFewShot that keeps the demos it has when optimisation is halted: the traces bootstrapped
    before the stop make the compiled program, instead of the stop losing them."""

    def _bootstrap(self, *, max_bootstraps: int | None = None) -> None:
        try:
            super()._bootstrap(max_bootstraps=max_bootstraps)
        except Halted:
            # BootstrapFewShot fills name2traces as examples succeed; the labelled demos it would sample
            # from the rest are left out (which examples were bootstrapped is lost with the stop).
            self.validation: list[dspy.Example] = []
            self.halted = True


class Built:
    """An optimiser ready to compile, with the GEPA stop rule when it has one."""

    def __init__(self, optimizer: Any, stop_rule: PerfectTrainStop | None = None):
        self.optimizer = optimizer
        self.stop_rule = stop_rule


def build_optimizer(config: OptimizerConfig, task: Task, task_lm: dspy.LM, proposer: dspy.LM, threads: int,
                    out_dir: Path | None = None) -> Built:
    """The DSPy optimiser the `optimizer/` config names, with the validator as its metric."""
    name = config.name
    params = config.params()
    if name in ("bootstrap", "mipro"):
        # DSPy gives up on compiling after max_errors failed examples (10 by default). A provider fault now
        # stops optimisation on its own (program.OnInstance), so what fails here is the model's reply: a
        # wrong answer like any other, counted by the metric, not a reason to abandon the run.
        params.setdefault("max_errors", MAX_ERRORS)
    if name == "bootstrap":
        return Built(StoppableBootstrap(metric=success_metric(task), **params))
    if name == "mipro":
        return Built(dspy.MIPROv2(metric=success_metric(task), prompt_model=proposer, task_model=task_lm,
                                  num_threads=threads, **params))
    if name == "gepa":
        rule = PerfectTrainStop(float(params.get("perfect_score", 1.0))) if config.stop_on_perfect_train else None
        gepa_kwargs = dict(params.pop("gepa_kwargs", None) or {})
        if rule is not None:
            gepa_kwargs["stop_callbacks"] = [*_listed(gepa_kwargs.get("stop_callbacks")), rule]
            gepa_kwargs["callbacks"] = [*_listed(gepa_kwargs.get("callbacks")), rule]
        if out_dir is not None:
            params.setdefault("log_dir", str(out_dir / GEPA_LOG_DIR))
        return Built(dspy.GEPA(metric=feedback_metric(task), reflection_lm=proposer, num_threads=threads,
                               gepa_kwargs=gepa_kwargs, **params), rule)
    raise UsageError(f"unknown optimizer {name!r}; choose one of: {', '.join(OPTIMIZERS)}")


def _listed(value: Any) -> list[Any]:
    if value is None:
        return []
    return list(value) if isinstance(value, (list, tuple)) else [value]


def compile_kwargs(config: OptimizerConfig, task: Task, dev: list[Instance]) -> dict[str, Any]:
    """Arguments of `compile`: the config's `compile:` section, and the dev set as validation set."""
    kwargs = dict(config.compile)
    if config.name == "gepa":
        kwargs["valset"] = examples(task, dev)
    if config.name == "mipro":
        kwargs.update(valset=examples(task, dev), requires_permission_to_run=False)
        kwargs.setdefault("minibatch_size", min(35, len(dev)))  # MIPRO refuses batches above the dev size
    return kwargs


def oracle_proposer() -> dspy.LM:
    """The oracle's stand-in proposer (it cannot write prompts): one fixed, neutral proposal. Not an LLM."""
    from csp.oracle.proposer import FixedProposalEngine

    return dspy.LM("oracle/proposer", engine=FixedProposalEngine(), cache=False, num_retries=0)
