"""SayCan and HMAS-2 scripted with DummyLM on a discrete task (gridworld, boxlift) and a motion task
(path_racecars): success, an illegal proposal caught, the step limit."""

import dspy
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.dummies import DummyLM

from csp.methods.hmas2 import HMAS2
from csp.methods.saycan import END_STEP, SayCan, likelihood_from_logprobs
from csp.tasks.base import get_task
from csp.tasks.store import load_instances

GRID = get_task("gridworld")
GRID_I = load_instances("gridworld")[0]
LIFT = get_task("boxlift")
LIFT_I = load_instances("boxlift")[0]
CARS = get_task("path_racecars")
CARS_I = load_instances("path_racecars")[0]


def run(method, task, instance, answers):
    lm = DummyLM(answers)
    with dspy.context(lm=lm, adapter=ChatAdapter()):
        return method(question=task.prompt(instance), problem=instance), lm


def reference_texts(task, instance):
    return [[a.text for a in step] for step in task.plan_steps(instance, task.parse(instance.reference.answer))]


# -- SayCan ---------------------------------------------------------------------------------
def test_saycan_follows_the_ranking_to_the_goal_on_gridworld():
    steps = reference_texts(GRID, GRID_I)
    state, answers = GRID.initial_state(GRID_I), []
    for (text,) in steps:
        candidates = [a.text for a in GRID.legal_actions(GRID_I, state)]
        answers.append({"ranking": [candidates.index(text)] + [i for i in range(len(candidates)) if candidates[i] != text]})
        state = GRID.apply_step(GRID_I, state, [a for a in GRID.legal_actions(GRID_I, state) if a.text == text])
    pred, _ = run(SayCan(GRID), GRID, GRID_I, answers)
    assert pred.stop_reason == "goal"
    assert GRID.check(GRID_I, pred.answer).valid
    assert [s["data"]["chosen"] for s in pred.trace] == [t for (t,) in steps]


def test_saycan_feasibility_overrides_an_illegal_first_choice_on_boxlift():
    # Step 1: take (88, [0, 1]); then the LLM prefers a candidate reusing lifter 0, which the
    # simulator rejects (feasibility 0), so the next ranked feasible one is taken.
    method = SayCan(LIFT, max_steps=1)
    state = LIFT.initial_state(LIFT_I)
    first = method._candidates(LIFT_I, state, [])
    take = [a.text for a in first].index("(88, [0, 1])")
    chosen = next(a for a in first if a.text == "(88, [0, 1])")
    second = method._candidates(LIFT_I, state, [chosen])
    texts = [a.text for a in second]
    reuse = next(i for i, t in enumerate(texts) if "[0" in t and t != END_STEP)
    legal = next(i for i, t in enumerate(texts) if t == "(49, [2])") if "(49, [2])" in texts else None
    order = [reuse] + [i for i in range(len(texts)) if i != reuse]
    pred, _ = run(method, LIFT, LIFT_I, [{"ranking": [take]}, {"ranking": order}, {"ranking": [len(texts) - 1]},
                                         {"ranking": [0]}])
    decision = pred.trace[1]["data"]
    assert decision["feasibility"][reuse] == 0.0 and decision["chosen"] != texts[reuse]
    if legal is not None:
        assert decision["scores"][legal] > 0
    assert pred.stop_reason == "step_limit" and pred.rounds == 1


def test_saycan_stops_at_the_step_limit_on_path_racecars():
    pred, lm = run(SayCan(CARS, max_steps={"path_racecars": 2, "default": 9}), CARS, CARS_I,
                   [{"ranking": [0]}] * 8)  # index 0 is the motion prefilter's nearest-to-goal move or a wait
    assert pred.stop_reason in {"step_limit", "goal"}
    assert pred.rounds <= 2 and len([c for c in lm.history]) <= 4
    assert not isinstance(CARS.parse(pred.answer), type(None))


def test_saycan_reaches_the_goal_on_path_racecars_by_ranking_the_goal_move_first():
    state = CARS.initial_state(CARS_I)
    method = SayCan(CARS)
    texts = [a.text for a in method._candidates(CARS_I, state, [])]
    goal_moves = [i for i, a in enumerate(method._candidates(CARS_I, state, []))
                  if CARS.is_goal(CARS_I, CARS.apply_step(CARS_I, state, [a]))]
    assert goal_moves, texts
    pred, _ = run(method, CARS, CARS_I, [{"ranking": [goal_moves[0]]}, {"ranking": [len(texts)]}])
    assert pred.stop_reason == "goal"
    assert CARS.check(CARS_I, pred.answer).valid


def test_logprob_likelihood_reads_index_tokens_and_falls_back_without_them():
    output = {"text": "1", "logprobs": {"content": [{"token": "1", "logprob": -0.1, "top_logprobs": [
        {"token": "1", "logprob": -0.1}, {"token": "0", "logprob": -2.5}, {"token": "x", "logprob": -3.0}]}]}}
    probs = likelihood_from_logprobs(output, 3)
    assert probs[1] > probs[0] > probs[2] == 0.0
    assert likelihood_from_logprobs("1", 3) is None
    # The DummyLM returns no log-probabilities: scoring=logprobs falls back to the ranking.
    pred, _ = run(SayCan(GRID, scoring="logprobs", max_steps=1), GRID, GRID_I, [{"ranking": [0]}] * 2)
    assert pred.trace[0]["data"]["likelihood_source"].startswith("ranking")


# -- HMAS-2 ---------------------------------------------------------------------------------
def test_hmas2_executes_the_planners_steps_to_the_goal_on_gridworld_without_reviews():
    answers = [{"step": step} for step in reference_texts(GRID, GRID_I)]
    pred, lm = run(HMAS2(GRID), GRID, GRID_I, answers)
    assert pred.stop_reason == "goal" and GRID.check(GRID_I, pred.answer).valid
    assert {s["kind"] for s in pred.trace} == {"hmas2_propose"}  # single robot: no local agents
    assert len(lm.history) == len(answers)


def test_hmas2_catches_an_illegal_proposal_and_retries_with_feedback():
    steps = reference_texts(GRID, GRID_I)
    answers = [{"step": ["C9,9"]}, {"step": steps[0]}] + [{"step": s} for s in steps[1:]]
    pred, lm = run(HMAS2(GRID), GRID, GRID_I, answers)
    first, second = pred.trace[0]["data"], pred.trace[1]["data"]
    assert "not a legal action" in first["problem"] and second["problem"] is None
    assert "rejected" in second["feedback"]
    assert pred.stop_reason == "goal" and GRID.check(GRID_I, pred.answer).valid


def test_hmas2_gives_up_after_the_syntax_retries():
    pred, _ = run(HMAS2(GRID, syntax_retries=1), GRID, GRID_I, [{"step": ["nowhere"]}, {"step": []}])
    assert pred.stop_reason == "no_legal_step" and pred.rounds == 0


def test_hmas2_replans_once_on_objection_and_reviews_each_robot_on_boxlift():
    steps = reference_texts(LIFT, LIFT_I)
    answers = [{"step": steps[0]}, {"reply": "I Agree"}, {"reply": "I object: lift the 85 first"},
               {"step": steps[0]}]  # re-planned (same) step: executed without a second review
    pred, _ = run(HMAS2(LIFT, max_steps=1), LIFT, LIFT_I, answers)
    kinds = [s["kind"] for s in pred.trace]
    assert kinds == ["hmas2_propose", "hmas2_review", "hmas2_review", "hmas2_propose"]
    assert "lift the 85 first" in pred.trace[3]["data"]["feedback"]
    assert pred.stop_reason == "step_limit" and pred.rounds == 1


def test_hmas2_on_path_racecars_reaches_the_goal_and_respects_the_step_limit():
    state = CARS.initial_state(CARS_I)
    goal = next(a.text for a in CARS.legal_actions(CARS_I, state)
                if CARS.is_goal(CARS_I, CARS.apply_step(CARS_I, state, [a])))
    pred, _ = run(HMAS2(CARS), CARS, CARS_I, [{"step": [goal]}, {"reply": "I Agree"}])
    assert pred.stop_reason == "goal" and CARS.check(CARS_I, pred.answer).valid
    wait = next(a.text for a in CARS.legal_actions(CARS_I, state) if "wait" in a.text)
    pred, _ = run(HMAS2(CARS, max_steps=2), CARS, CARS_I, [{"step": [wait]}, {"reply": "I Agree"}] * 2)
    assert pred.stop_reason == "step_limit" and pred.rounds == 2
    assert not CARS.check(CARS_I, pred.answer).valid
