"""The oracle answers from the call context (the instance evaluated, the predictor asking), and reads a
request's text back only where no context reaches it (a loopback HTTP server's thread)."""

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.lm15 import Message, Request

from csp.context import current_call, current_instance, evaluated_instance, evaluating
from csp.episode import history_text
from csp.oracle.engine import OracleEngine
from csp.oracle.registry import OracleError
from csp.oracle.roles import AGENT_ANSWER, AGENT_STEP
from csp.signatures import ProposeStep, RankActions, Steer, WriteChecker
from csp.tasks.base import get_task
from csp.tasks.store import load_instances

TASK = get_task("gridworld")
INSTANCES = load_instances("gridworld")[:3]


def inputs_for(signature, instance):
    """Input values a method would send for `signature` on `instance` in its first step."""
    state = TASK.initial_state(instance)
    legal = [a.text for a in TASK.legal_actions(instance, state)]
    values = {"question": TASK.prompt(instance), "history": history_text([]), "state": TASK.describe_state(instance, state),
              "candidates": legal, "legal_actions": "\n".join(legal), "feedback": "", "answer": "<<<[]>>>",
              "execution_output": "", "checker_verdict": "Incorrect: empty: no cells", "complexity_summary": "",
              "conversation": dspy.History(messages=[]),  # the CSP roles' earlier rounds: none in the first
              # A ReAct trajectory after one tool call: its own field markers sit inside the field's text.
              "trajectory": "[[ ## thought_0 ## ]]\nRun it.\n\n[[ ## observation_0 ## ]]\n<<<[]>>>"}
    return {name: values[name] for name in signature.input_fields}


def ask(engine, signature, instance, *, in_context: bool):
    """The reply text of `engine` to one predictor call, made inside an evaluation or as bare text."""
    inputs = inputs_for(signature, instance)
    messages = ChatAdapter().format(signature, [], inputs)
    request = Request(model="oracle", system=messages[0]["content"], messages=(Message.user(messages[-1]["content"]),))
    if not in_context:
        return engine.complete(request).message.text
    replies = []

    class Capture(OracleEngine):
        def complete(self, request):
            response = engine.complete(request)
            replies.append(response.message.text)
            return response

    lm = dspy.LM("oracle/gridworld", engine=Capture(TASK), cache=False, num_retries=0)
    with dspy.context(lm=lm, adapter=ChatAdapter()), evaluating(instance):
        dspy.Predict(signature)(**inputs)
    return replies[0]


@pytest.mark.parametrize("signature", [Steer, WriteChecker, RankActions, ProposeStep, AGENT_STEP, AGENT_ANSWER])
def test_the_text_of_a_request_gets_the_answer_the_call_context_gets(signature):
    instance = INSTANCES[1]
    in_context = ask(OracleEngine(TASK, []), signature, instance, in_context=True)
    as_text = ask(OracleEngine(TASK, INSTANCES), signature, instance, in_context=False)
    assert in_context == as_text and "[[ ## " in in_context
    if signature is AGENT_STEP:  # the trajectory read from text keeps its observation: the agent finishes
        assert "[[ ## next_tool_name ## ]]\nfinish" in as_text


def test_outside_any_context_an_unknown_request_is_an_oracle_error():
    with pytest.raises(OracleError, match="no instance"):
        ask(OracleEngine(TASK, INSTANCES[:1]), Steer, INSTANCES[2], in_context=False)
    with pytest.raises(OracleError, match="chat-adapter"):
        OracleEngine(TASK, INSTANCES).complete(Request(model="oracle", messages=(Message.user("plan this"),)))


def test_a_predictor_call_is_recorded_while_it_runs_and_instances_nest():
    seen = []

    class Probe(OracleEngine):
        def complete(self, request):
            seen.append((current_call(), current_instance(), evaluated_instance()))
            return super().complete(request)

    outer, inner = INSTANCES[0], INSTANCES[0].model_copy(update={"id": "moved", "reference": None})
    lm = dspy.LM("oracle/gridworld", engine=Probe(TASK), cache=False, num_retries=0)
    inputs = inputs_for(Steer, outer)
    with dspy.context(lm=lm, adapter=ChatAdapter()), evaluating(outer), evaluating(inner):
        decision = dspy.Predict(Steer)(**inputs).decision
        assert current_call() is None  # the call ended with its predictor
    call, current, evaluated = seen[0]
    assert call.signature.output_fields.keys() == Steer.output_fields.keys() and call.inputs == inputs
    assert (current.id, evaluated.id, decision) == ("moved", outer.id, "continue")
    assert current_instance() is None and evaluated_instance() is None


def test_a_compiled_predictor_is_answered_as_its_signature_whatever_its_instructions_and_demos():
    instance, other = INSTANCES[0], INSTANCES[2]
    lm = dspy.LM("oracle/gridworld", engine=OracleEngine(TASK), cache=False, num_retries=0)
    compiled = dspy.Predict(RankActions.with_instructions("Rank the moves."))
    compiled.demos = [dspy.Example(**inputs_for(RankActions, other), ranking=[1, 0])]  # another instance's demo
    with dspy.context(lm=lm, adapter=ChatAdapter()), evaluating(instance):
        plain = dspy.Predict(RankActions)(**inputs_for(RankActions, instance)).ranking
        assert plain and compiled(**inputs_for(RankActions, instance)).ranking == plain
