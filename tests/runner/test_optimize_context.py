"""Optimisation calls the program as a run does: with its instance marked as the one under evaluation,
in DSPy's evaluation threads too, so the oracle finds train and dev instances by context."""

import dspy

from csp.context import current_instance
from csp.optimize import OnInstance, examples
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
