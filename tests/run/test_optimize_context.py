"""Optimisation calls the program as a run does: with its instance marked as the one under evaluation,
in DSPy's evaluation threads too, so the oracle finds train and dev instances by context; a provider
fault stops the evaluation rather than being scored, and every judged answer reaches the scoreboard."""

import dspy
import pytest

from csp.context import current_instance
from csp.faults import TruncatedReply
from csp.optimize import OnInstance, examples
from csp.optimize.halt import Halt, Halted
from csp.optimize.program import Session
from csp.optimize.scoreboard import Scoreboard
from csp.tasks.base import get_task
from csp.tasks.store import load_instances


class Seen(dspy.Module):
    """A program that answers with the id of the instance under evaluation (none: "none")."""

    def forward(self, question: str, problem):
        instance = current_instance()
        return dspy.Prediction(answer=instance.id if instance is not None else "none")


def test_each_example_is_evaluated_inside_its_instance():
    task = get_task("gridworld")
    dev = load_instances("gridworld", "dev", per_tier=1)
    devset = examples(task, dev)
    result = dspy.Evaluate(devset=devset, metric=lambda example, pred, trace=None: pred.answer == example.instance_id,
                           num_threads=2, display_progress=False)(OnInstance(Seen()))
    assert result.score == 100.0
    assert Seen()(question="q", problem=dev[0]).answer == "none"  # unwrapped, outside any evaluation


class Failing(dspy.Module):
    """A program whose every call fails the way `error` says."""

    def __init__(self, error: Exception):
        super().__init__()
        self.error = error

    def forward(self, question: str, problem):
        raise self.error


def _session(task):
    return Session(task, Halt(), Scoreboard())


def test_an_infrastructure_fault_stops_the_evaluation_instead_of_scoring_zero():
    """DSPy's Evaluate counts an exception as a failed example; a provider fault must stop it instead."""
    task = get_task("gridworld")
    devset = examples(task, load_instances("gridworld", "dev", per_tier=1))
    session = _session(task)
    program = OnInstance(Failing(ConnectionRefusedError(111, "Connection refused")), session)
    with pytest.raises(Halted):
        dspy.Evaluate(devset=devset, metric=lambda example, pred, trace=None: 0.0, num_threads=2,
                      display_progress=False)(program)
    assert session.halt.stop is not None and session.halt.stop.fault.reason == "connection_refused"
    assert session.scoreboard.entries == {}  # nothing was judged


def test_a_model_fault_stays_a_failed_example():
    """A reply cut at the output limit is the model's own failure: scored, and optimisation goes on."""
    task = get_task("gridworld")
    devset = examples(task, load_instances("gridworld", "dev", per_tier=1))
    session = _session(task)
    result = dspy.Evaluate(devset=devset, metric=lambda example, pred, trace=None: 1.0, num_threads=2,
                           display_progress=False, max_errors=len(devset) + 1)(
        OnInstance(Failing(TruncatedReply(64)), session))
    assert result.score == 0.0 and session.halt.stop is None


def test_each_judged_answer_reaches_the_scoreboard_under_its_program():
    task = get_task("gridworld")
    dev = load_instances("gridworld", "dev", per_tier=1)
    session = _session(task)
    dspy.Evaluate(devset=examples(task, dev), metric=lambda example, pred, trace=None: 1.0, num_threads=2,
                  display_progress=False)(OnInstance(Seen(), session))
    [entry] = session.scoreboard.entries.values()
    assert set(entry.verdicts) == {i.id for i in dev} and not any(v.valid for v in entry.verdicts.values())
    best = session.scoreboard.best([i.id for i in dev])
    assert best is not None and best.dev_success == 0.0 and best.key == entry.key
