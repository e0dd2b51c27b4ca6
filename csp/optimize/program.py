"""The program as the optimisers see it: DSPy examples of the task's instances, the validator as metric,
and the wrapper that runs each rollout as a run would (inside its instance, csp.context), turns an
infrastructure fault into a stop instead of a failed example, and reports each verdict to the scoreboard."""

from __future__ import annotations

from typing import Any

import dspy

from csp.context import evaluating
from csp.faults import classify
from csp.optimize.checkpoint import DevResult
from csp.optimize.halt import Halt, Halted
from csp.optimize.scoreboard import Scoreboard, Verdict
from csp.tasks.base import Instance, Scoring, Task


def examples(task: Task, instances: list[Instance]) -> list[dspy.Example]:
    """DSPy examples whose inputs are the question and the instance the validator needs."""
    return [dspy.Example(question=task.prompt(inst), problem=inst, instance_id=inst.id).with_inputs("question", "problem")
            for inst in instances]


class Session:
    """What every rollout of one optimisation reports to: the halt latch, the scoreboard and the task that judges."""

    def __init__(self, task: Task, halt: Halt, scoreboard: Scoreboard):
        self.task = task
        self.halt = halt
        self.scoreboard = scoreboard

    def __deepcopy__(self, memo: dict[int, Any]) -> Session:
        return self  # shared by every copy the optimisers make of the program


class OnInstance(dspy.Module):
    """A program called as a run calls it: with its instance marked as the one under evaluation (csp.context),
    so whatever looks the instance up (the oracle) finds it while DSPy evaluates and compiles on other threads.

    With a session, an infrastructure fault (connection, timeout, 5xx or rate limit after the retries, a
    rejected key) latches the stop and raises `Halted`: DSPy would otherwise score it as a wrong answer.
    A model fault (a truncated or unreadable reply) is the model's own and stays a failed example.
    """

    def __init__(self, program: dspy.Module, session: Session | None = None):
        super().__init__()
        self.program = program
        self.session = session

    def forward(self, question: str, problem: Instance) -> Any:
        with evaluating(problem):
            try:
                pred = self.program(question=question, problem=problem)
                if self.session is not None:
                    self._record(problem, pred)
            except Halted:
                raise
            except Exception as exc:
                if self.session is None:
                    raise
                fault = classify(exc)  # an error of the harness itself (here, the recording) is one too
                if not fault.is_infrastructure:
                    raise
                self.session.halt.fault(fault)
                raise Halted(fault.message) from exc
        return pred

    def _record(self, problem: Instance, pred: Any) -> None:
        """The validator's verdict on the answer, for the scoreboard."""
        assert self.session is not None
        answer = str(getattr(pred, "answer", "") or "")
        verdict = self.session.task.check(problem, answer, Scoring.STRICT)
        self.session.scoreboard.record(self.program, problem.id,
                                       Verdict(valid=verdict.valid, code=verdict.code, answer=answer))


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


def evaluate(program: dspy.Module, devset: list[dspy.Example], task: Task, threads: int) -> DevResult:
    """Strict success on the dev set, with each instance's verdict and answer."""
    # Every example may fail as a model fault (a wrong answer); only Halted ends the evaluation early.
    result = dspy.Evaluate(devset=devset, metric=success_metric(task), num_threads=threads, max_errors=len(devset) + 1,
                           display_progress=True, provide_traceback=False)(program)
    rows = []
    for example, pred, _score in result.results:
        answer = getattr(pred, "answer", "") or ""
        verdict = task.check(example.problem, answer, Scoring.STRICT)
        rows.append({"instance_id": example.instance_id, "valid": verdict.valid, "code": verdict.code,
                     "answer": answer})
    rows.sort(key=lambda r: r["instance_id"])
    return DevResult(success=sum(r["valid"] for r in rows) / len(rows) if rows else 0.0, rows=rows)
