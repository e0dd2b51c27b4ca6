"""Every registered method on every registered task has oracle coverage: each signature its predictors ask
with has a responder (a static check over the built programs), and a live sample runs end to end."""

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter

from csp.context import evaluating
from csp.lm import ModelConfig, build_lm
from csp.methods import method_class, method_names
from csp.oracle.registry import OracleError, describe, has_responder, responder_for
from csp.tasks.base import all_task_names, get_task
from csp.tasks.store import load_instances

ORACLE = ModelConfig(id="oracle", provider="oracle", name="oracle")


@pytest.mark.parametrize("task_name", all_task_names())
def test_every_signature_of_every_method_has_a_responder(task_name):
    task = get_task(task_name)
    missing = [f"{kind}.{name}: {describe(predictor.signature)}"
               for kind in method_names()
               for name, predictor in method_class(kind)(task).named_predictors()
               if not has_responder(predictor.signature)]
    assert not missing, missing


def test_a_signature_without_a_responder_is_named_in_the_error():
    class RatePlan(dspy.Signature):
        """A role the oracle has never heard of."""

        question: str = dspy.InputField()
        score: int = dspy.OutputField()

    assert not has_responder(RatePlan)
    with pytest.raises(OracleError, match="RatePlan"):
        responder_for(RatePlan)


@pytest.mark.parametrize("kind", method_names())
def test_every_method_solves_a_gridworld_instance_with_the_oracle(kind):
    task = get_task("gridworld")
    instance = load_instances("gridworld")[0]
    # The oracle is told no instances: it answers from the call context alone.
    lm = build_lm(ORACLE, task=task, instances=[])
    program = method_class(kind)(task)
    with dspy.context(lm=lm, adapter=ChatAdapter()), evaluating(instance):
        result = program(question=task.prompt(instance), problem=instance)
    verdict = task.check(instance, result.answer)
    assert verdict.valid and verdict.metrics["cost"] == instance.reference.cost, (kind, verdict)
