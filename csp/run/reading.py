"""What the runner reads of a method's result: the paper verdict and the sandbox time of its programs."""

from __future__ import annotations

from csp.methods.result import MethodResult
from csp.published.paper.reading import released_verdict
from csp.tasks.base import Instance, Scoring, Task, Verdict
from csp.variants.view import VariantTask


def paper_verdict(task: Task | VariantTask, instance: Instance, result: MethodResult) -> Verdict:
    """The published evaluation of a method's result under `paper` scoring.

    A task with a released checker declares (`offers.paper_reading`) which texts its released evaluation
    judges: the program's output after the too-long rule, and for most tasks the last response
    too (csp.published.paper.reading). A task without one is solved when any of the final answer,
    the program output or the response text passes.
    """
    reading = task.offers.paper_reading
    if reading is not None:
        return released_verdict(reading, result, lambda text: task.check(instance, text, Scoring.PAPER))
    first: Verdict | None = None
    for text in result.candidate_answers():
        verdict = task.check(instance, text, Scoring.PAPER)
        if verdict.valid:
            return verdict
        first = first or verdict
    return first or Verdict.fail("no_answer", "the method produced no answer")


def sandbox_seconds(result: MethodResult | None) -> float:
    """Wall seconds the sandbox spent on this instance's programs (none when the method failed)."""
    return result.trace.sandbox_seconds() if result is not None else 0.0
