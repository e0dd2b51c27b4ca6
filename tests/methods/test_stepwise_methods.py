"""SayCan and HMAS-2 over the incremental interface: scripted runs on discrete and motion tasks, the
LLM's own top-k pre-filter and the simulator's feasibility, both baselines with no reference, solver
or bound anywhere, and candidate libraries that are not the reference's own points."""

import json
import math

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.dummies import DummyLM

from csp.methods.hmas2 import HMAS2
from csp.methods.saycan import END_STEP, SayCan, likelihood_from_logprobs, top_k
from csp.motion import skills as _motion_skills
from csp.tasks.base import IllegalAction, ParseError, get_task
from csp.tasks.store import load_instances

GRID = get_task("gridworld")
GRID_I = load_instances("gridworld")[0]
LIFT = get_task("boxlift")
LIFT_I = load_instances("boxlift")[0]
CARS = get_task("path_racecars")
# One car with a clear straight run to its goal and an obstacle off its way (stored instances change).
CARS_I = CARS.load_instance({"task": "path_racecars", "id": "t0_00", "tier": 1, "seed": 0, "workspace": [0, 0, 20, 10],
                             "v_max": 2.0, "t_max": 30.0, "clearance": 0.1, "separation": 0.6,
                             "obstacles": {"o": [[9.0, 7.0], [11.0, 7.0], [11.0, 9.0], [9.0, 9.0]]},
                             "robots": {"car_1": {"start": [1, 5], "goal": [18.5, 4.5, 19.5, 5.5], "radius": 0.3}}})
BLOCKS = get_task("blocksworld")
BLOCKS_I = load_instances("blocksworld")[-1]
STEPWISE_TASKS = ["blocksworld", "boxlift", "boxnet", "boxnet_v2", "gridworld", "path_racecars", "path_drones",
                  "shape_formation"]


def run(method, task, instance, answers):
    lm = DummyLM(answers)
    with dspy.context(lm=lm, adapter=ChatAdapter()):
        return method(question=task.prompt(instance), problem=instance), lm


def reference_texts(task, instance):
    return [[a.text for a in step] for step in task.plan_steps(instance, task.parse(instance.reference.answer))]


def _legal(task, instance, state, actions):
    try:
        task.apply_step(instance, state, actions)
    except IllegalAction:
        return False
    return True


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
    assert [s.chosen for s in pred.trace] == [t for (t,) in steps]


def test_saycan_offers_every_legal_action_and_prefilters_by_the_llms_own_top_k():
    state = BLOCKS.initial_state(BLOCKS_I)
    legal = [a.text for a in BLOCKS.legal_actions(BLOCKS_I, state)]
    method = SayCan(BLOCKS, k=2, max_steps=1)
    assert [a.text for a in method._candidates(BLOCKS_I, state, [])] == legal and len(legal) > 2
    order = list(range(len(legal)))[::-1]  # the LLM likes the task's last action best
    pred, _ = run(method, BLOCKS, BLOCKS_I, [{"ranking": order}])
    decision = pred.trace[0]
    assert decision.candidates == legal and decision.chosen == legal[-1]
    assert sum(p > 0 for p in decision.likelihood) == 2  # only the LLM's own two best keep a likelihood
    assert top_k([0.5, 0.0, 0.9, 0.5], 2) == [0.5, 0.0, 0.9, 0.0]


def test_saycan_feasibility_overrides_an_illegal_first_choice_on_boxlift():
    # Step 1: take (88, [0, 1]); then the LLM prefers a candidate reusing lifter 0, which the
    # simulator rejects (feasibility 0), so the next ranked feasible one is taken.
    method = SayCan(LIFT, max_steps=1)
    state = LIFT.initial_state(LIFT_I)
    first = [a.text for a in method._candidates(LIFT_I, state, [])]
    take = first.index("(88, [0, 1])")
    chosen = LIFT.legal_actions(LIFT_I, state)[take]
    texts = [a.text for a in method._candidates(LIFT_I, state, [chosen])]
    reuse = next(i for i, t in enumerate(texts) if "[0" in t and t != END_STEP)
    second = method._candidates(LIFT_I, state, [chosen])
    fits = next(i for i, a in enumerate(second) if a.text != END_STEP and _legal(LIFT, LIFT_I, state, [chosen, a]))
    order = [reuse, fits]
    pred, _ = run(method, LIFT, LIFT_I, [{"ranking": [take]}, {"ranking": order}, {"ranking": [len(texts) - 1]},
                                         {"ranking": [0]}])
    decision = pred.trace[1]
    assert decision.feasibility[reuse] == 0.0 and decision.chosen == texts[fits]
    assert pred.stop_reason == "step_limit" and pred.rounds == 1


def test_saycan_ends_the_step_when_the_llms_top_k_are_all_infeasible():
    method = SayCan(LIFT, k=1, max_steps=1)
    state = LIFT.initial_state(LIFT_I)
    take = [a.text for a in method._candidates(LIFT_I, state, [])].index("(88, [0, 1])")
    chosen = LIFT.legal_actions(LIFT_I, state)[take]
    texts = [a.text for a in method._candidates(LIFT_I, state, [chosen])]
    reuse = next(i for i, t in enumerate(texts) if "[0" in t and t != END_STEP)
    pred, _ = run(method, LIFT, LIFT_I, [{"ranking": [take]}, {"ranking": [reuse] + list(range(len(texts)))}])
    assert pred.trace[1].chosen is None  # a feasible candidate ranked second is not scored at k = 1
    assert pred.rounds == 1 and len(LIFT.parse(pred.answer).steps[0].assignments) == 1


def test_saycan_discounts_a_return_to_a_visited_state():
    state = GRID.initial_state(GRID_I)
    legal = GRID.legal_actions(GRID_I, state)
    first = next(i for i, a in enumerate(legal) if a.text not in GRID_I.goals)  # back from a goal is a new state
    after = GRID.apply_step(GRID_I, state, [legal[first]])
    back = [a.text for a in GRID.legal_actions(GRID_I, after)].index(state[0])
    pred, _ = run(SayCan(GRID, max_steps=2, revisit_factor=0.25), GRID, GRID_I,
                  [{"ranking": [first]}, {"ranking": [back]}])
    second = pred.trace[1]
    assert second.feasibility[back] == 0.25 and second.chosen == state[0]


def test_saycan_stops_at_the_step_limit_on_path_racecars():
    pred, lm = run(SayCan(CARS, max_steps={"path_racecars": 2, "default": 9}), CARS, CARS_I,
                   [{"ranking": [0]}] * 8)  # index 0 is a robot's wait
    assert pred.stop_reason in {"step_limit", "goal"}
    assert pred.rounds <= 2 and len(lm.history) <= 4
    assert not isinstance(CARS.parse(pred.answer), ParseError)


def test_saycan_reaches_the_goal_on_path_racecars_by_ranking_the_goal_move_first():
    state = CARS.initial_state(CARS_I)
    method = SayCan(CARS)
    candidates = method._candidates(CARS_I, state, [])
    goal_moves = [i for i, a in enumerate(candidates) if CARS.is_goal(CARS_I, CARS.apply_step(CARS_I, state, [a]))]
    assert goal_moves, [a.text for a in candidates]
    pred, _ = run(method, CARS, CARS_I, [{"ranking": [goal_moves[0]]}, {"ranking": [len(candidates)]}])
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
    assert pred.trace[0].likelihood_source.startswith("ranking")


# -- HMAS-2 ---------------------------------------------------------------------------------
def test_hmas2_executes_the_planners_steps_to_the_goal_on_gridworld_without_reviews():
    answers = [{"step": step} for step in reference_texts(GRID, GRID_I)]
    pred, lm = run(HMAS2(GRID), GRID, GRID_I, answers)
    assert pred.stop_reason == "goal" and GRID.check(GRID_I, pred.answer).valid
    assert {s.kind for s in pred.trace} == {"hmas2_propose"}  # single robot: no local agents
    assert len(lm.history) == len(answers)


def test_hmas2_catches_an_illegal_proposal_and_retries_with_feedback():
    steps = reference_texts(GRID, GRID_I)
    answers = [{"step": ["C9,9"]}, {"step": steps[0]}] + [{"step": s} for s in steps[1:]]
    pred, lm = run(HMAS2(GRID), GRID, GRID_I, answers)
    first, second = pred.trace[0], pred.trace[1]
    assert "not a legal action" in first.problem and second.problem is None
    assert "rejected" in second.feedback
    assert pred.stop_reason == "goal" and GRID.check(GRID_I, pred.answer).valid


def test_hmas2_gives_up_after_the_syntax_retries():
    pred, _ = run(HMAS2(GRID, syntax_retries=1), GRID, GRID_I, [{"step": ["nowhere"]}, {"step": []}])
    assert pred.stop_reason == "no_legal_step" and pred.rounds == 0


def test_hmas2_replans_once_on_objection_and_reviews_each_robot_on_boxlift():
    steps = reference_texts(LIFT, LIFT_I)
    answers = [{"step": steps[0]}, {"reply": "I Agree"}, {"reply": "I object: lift the 85 first"},
               {"step": steps[0]}]  # re-planned (same) step: executed without a second review
    pred, _ = run(HMAS2(LIFT, max_steps=1), LIFT, LIFT_I, answers)
    kinds = [s.kind for s in pred.trace]
    assert kinds == ["hmas2_propose", "hmas2_review", "hmas2_review", "hmas2_propose"]
    assert "lift the 85 first" in pred.trace[3].feedback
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


# -- no reference, solver or bound anywhere ---------------------------------------------------
def _forbid(monkeypatch, owner, name):
    def refuse(*_a, **_k):
        raise AssertionError(f"a step-wise baseline reached {name}")
    monkeypatch.setattr(owner, name, refuse)


def _blind(monkeypatch, task):
    """The task with its solver, bound, plan replay and (where present) its planners refused."""
    for name in ("solve", "distance_to_goal", "plan_steps"):
        _forbid(monkeypatch, type(task), name)
    if task.name == "shape_formation":
        from csp.tasks.shape_formation import plan as shape_plan

        for name in ("reference", "choose_slots"):
            if hasattr(shape_plan, name):
                _forbid(monkeypatch, shape_plan, name)
    if task.name.startswith("path_"):
        from csp.motion.roadmap import VisibilityPlanner
        from csp.tasks import motion_task as _motion

        _forbid(monkeypatch, VisibilityPlanner, "graph")
        _forbid(monkeypatch, _motion, "plan_visibility")


def _unreferenced(task):
    """A richer instance of the task, loaded afresh without its stored reference."""
    instances = load_instances(task.name)
    chosen = next((i for i in instances if i.tier >= 2), instances[-1])
    return task.load_instance(chosen.model_dump(mode="json", exclude={"reference"}))


@pytest.mark.parametrize("name", STEPWISE_TASKS)
def test_both_baselines_run_with_no_reference_solver_or_bound(name, monkeypatch):
    task = get_task(name)
    _blind(monkeypatch, task)
    instance = _unreferenced(task)
    assert instance.reference is None
    question = task.prompt(instance)

    saycan = SayCan(task, max_steps=3)
    saycan.rank = lambda **kw: dspy.Prediction(ranking=list(range(len(kw["candidates"])))[::-1])
    pred = saycan(question=question, problem=instance)
    assert pred.trace and all(d.candidates for d in pred.trace)
    assert pred.rounds >= 1 and not isinstance(task.parse(pred.answer), ParseError)

    hmas2 = HMAS2(task, max_steps=3)
    hmas2.planner = lambda **kw: dspy.Prediction(step=[kw["legal_actions"].splitlines()[-1]])
    hmas2.reviewer = lambda **_kw: dspy.Prediction(reply="I Agree")
    pred = hmas2(question=question, problem=instance)
    assert pred.rounds >= 1 and not isinstance(task.parse(pred.answer), ParseError)


# -- candidate libraries are not the reference's points -----------------------------------------
def _near(p, points, tol):
    return any(math.dist(p, q) <= tol for q in points)


@pytest.mark.parametrize("name", ["path_racecars", "path_drones"])
def test_path_skill_libraries_hold_none_of_the_references_waypoints(name):
    task = get_task(name)
    overlap = total = 0
    for inst in load_instances(name):
        for robot, traj in json.loads(inst.reference.answer).items():
            here = tuple(inst.robots[robot].start)
            points = [s.to for s in _motion_skills.library(inst, robot, here) if s.to is not None]
            interior = [w[:2] for w in traj[1:-1]]  # the start is given and the end lies in the goal
            total += len(interior)
            overlap += sum(_near(w, points, 1e-3) for w in interior)
    assert total > 0 and overlap == 0, (overlap, total)
    assert task.legal_actions(inst, task.initial_state(inst))


def test_shape_formation_offers_more_than_the_references_places():
    from csp.tasks.shape_formation.stepwise import candidate_slots

    used = offered = richer = closed_instances = 0
    for inst in load_instances("shape_formation"):
        slots = candidate_slots(inst)
        places = [m["place"] for m in json.loads(inst.reference.answer)]
        for shape, points in zip(inst.shapes, slots, strict=True):
            if shape.type == "line":
                continue  # the rule fixes a line's places: both ends and even gaps between
            mine = [p for p in places if _near(p, points, 1e-3)]  # 1 mm: above the 4-decimal rounding
            used += len(mine)
            offered += len(points)
        n_closed = [(s, pts) for s, pts in zip(inst.shapes, slots, strict=True) if s.type != "line"]
        if n_closed:
            closed_instances += 1
            richer += any(len(pts) > sum(b.color == s.color for b in inst.boxes.values()) for s, pts in n_closed)
    assert offered > 0 and used / offered <= 0.5, (used, offered)
    assert richer >= 0.9 * closed_instances, (richer, closed_instances)


def test_motion_corner_skills_keep_radius_plus_clearance_and_blocked_moves_are_not_offered():
    import shapely

    square = [[9.0, 4.0], [11.0, 4.0], [11.0, 6.0], [9.0, 6.0]]
    offset = 0.3 + 0.1 + _motion_skills.SLACK
    corners = _motion_skills.corner_points(square, offset)
    # A right-angled corner's mitre: radius + clearance + slack from both of its edges' lines.
    expected = [(9 - offset, 4 - offset), (11 + offset, 4 - offset), (11 + offset, 6 + offset), (9 - offset, 6 + offset)]
    assert [pytest.approx(p) for p in corners] == expected
    assert all(shapely.Polygon(square).distance(shapely.Point(p)) >= offset for p in corners)
    inst = CARS.load_instance({"task": "path_racecars", "id": "t0_00", "tier": 1, "seed": 0,
                               "workspace": [0, 0, 20, 10], "v_max": 2.0, "t_max": 30.0, "clearance": 0.1,
                               "separation": 0.6, "obstacles": {"o": square},
                               "robots": {"car_1": {"start": [1, 5], "goal": [18.5, 4.5, 19.5, 5.5], "radius": 0.3}}})
    offered = CARS.legal_actions(inst, CARS.initial_state(inst))
    targets = [tuple(a.data["to"]) for a in offered if a.data["kind"] == "move"]
    assert any("wait" in a.text for a in offered)
    assert (19.0, 5.0) not in targets and (18.5, 5.0) not in targets  # straight through the square
    assert any(math.dist(t, (9 - offset, 4 - offset)) < 1e-3 for t in targets)


def test_shape_formation_keeps_one_phase_per_shape():
    from csp.tasks.shape_formation.stepwise import candidate_slots

    task = get_task("shape_formation")
    for inst in load_instances("shape_formation"):
        slots = candidate_slots(inst)
        pick = next(((i, s) for i, s in enumerate(inst.shapes)
                     if s.type != "line" and len(slots[i]) > sum(b.color == s.color for b in inst.boxes.values())),
                    None)
        if pick is None:
            continue
        i, shape = pick
        state = task.initial_state(inst)
        actions = [a for a in task.legal_actions(inst, state) if a.data["shape"] == i]
        n = sum(b.color == shape.color for b in inst.boxes.values())
        first = actions[0]
        after = task.apply_step(inst, state, [first])
        other = next((a for a in actions if a.data["box"] != first.data["box"] and a.data["slot"] // n
                      != first.data["slot"] // n), None)
        if other is None:
            continue
        with pytest.raises(IllegalAction) as err:
            task.apply_step(inst, after, [other])
        assert err.value.code == "uneven_spacing"
        return
    pytest.fail("no instance with two legal phases on a closed shape")
