"""csp's validators as an inspect scorer: strict and paper verdicts, the broken rule's code and message, and the
plan's cost against the reference, with accuracy and its standard error overall and by tier.

The scorer runs in the harness: it reads the instance (reference included) from csp's store by the sample's id.
The text judged is the model's completion; after a csp method (csp.integrations.inspect_ai.solver) the paper
verdict reads the method's whole result, as `python -m csp` does.
"""

from __future__ import annotations

from inspect_ai.scorer import (
    CORRECT,
    INCORRECT,
    Metric,
    SampleScore,
    Score,
    Scorer,
    Target,
    accuracy,
    grouped,
    metric,
    scorer,
    stderr,
)
from inspect_ai.solver import TaskState

from csp.integrations.inspect_ai.samples import origin_of, resolve
from csp.methods.result import MethodResult
from csp.run.reading import paper_verdict
from csp.tasks.base import Scoring, Verdict

# Where csp's solvers leave the method's result for the scorer (TaskState.store).
RESULT_KEY = "csp_result"
VERDICTS = ("strict", "paper")


@metric
def cost_ratio() -> Metric:
    """Mean plan cost over the reference's, over the valid plans that have one (strict scoring)."""

    def compute(scores: list[SampleScore]) -> float:
        ratios = [float(s.score.metadata["ratio"]) for s in scores
                  if s.score.metadata and s.score.metadata.get("ratio") is not None]
        return sum(ratios) / len(ratios) if ratios else float("nan")

    return compute


def _value(verdict: Verdict) -> str:
    return CORRECT if verdict.valid else INCORRECT


def by_tier() -> list[Metric]:
    """Accuracy and its standard error per tier (the samples' `tier` metadata)."""
    return [grouped(accuracy(), "tier", all=False, name_template="tier{group_name}_accuracy"),
            grouped(stderr(), "tier", all=False, name_template="tier{group_name}_stderr")]


@scorer(metrics={"strict": [accuracy(), stderr(), *by_tier(), cost_ratio()],
                 "paper": [accuracy(), stderr(), *by_tier()]})
def csp_scorer() -> Scorer:
    """Judge the completion with the task's own validator under strict and paper scoring."""

    async def score(state: TaskState, target: Target) -> Score:
        task, instance = resolve(origin_of(state.metadata))
        answer = state.output.completion
        strict = task.check(instance, answer, Scoring.STRICT)
        stored = state.store.get(RESULT_KEY)
        if stored is not None:
            paper = paper_verdict(task, instance, MethodResult.model_validate(stored))
        else:
            paper = task.check(instance, answer, Scoring.PAPER)
        return verdict_score(strict, paper, answer, instance.tier)

    return score


def verdict_score(strict: Verdict, paper: Verdict, answer: str, tier: int) -> Score:
    """Both verdicts as one inspect Score: C/I per scoring, the broken rule's code and message, the cost ratio."""
    return Score(value={"strict": _value(strict), "paper": _value(paper)}, answer=answer,
                 explanation=f"strict {strict.code}: {strict.message}; paper {paper.code}: {paper.message}",
                 metadata={"strict_code": strict.code, "strict_message": strict.message,
                           "paper_code": paper.code, "paper_message": paper.message,
                           "ratio": strict.metrics.get("ratio"), "cost": strict.metrics.get("cost"), "tier": tier})
