"""Path-Racecars: every validator rule, exactness between waypoints, parsing, generator, frozen set."""

import json
import math
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from csp.geometry import position_at, segment_polygon_distance
from csp.motion.exact import ExactPlanner
from csp.tasks.base import IllegalAction, Scoring, get_task
from csp.tasks.motion_rules import MotionInstance, motion_problem
from csp.tasks.path_racecars.task import RacecarTier
from csp.tasks.store import generate_instances, load_instances, load_spec

TASK = get_task("path_racecars")
SQUARE = [[9.0, 4.0], [11.0, 4.0], [11.0, 6.0], [9.0, 6.0]]


def scene(goals=((18.5, 1, 19.5, 3), (18.5, 7, 19.5, 9)), obstacles=None, starts=((1, 2), (1, 8))) -> MotionInstance:
    robots = {f"car_{k + 1}": {"start": list(s), "goal": list(g), "radius": 0.3}
              for k, (s, g) in enumerate(zip(starts, goals, strict=True))}
    return MotionInstance(task="path_racecars", id="t0_00", tier=1, seed=0, workspace=[0, 0, 20, 10], v_max=2.0,
                          t_max=12.0, robots=robots, obstacles={"obstacle_1": SQUARE} if obstacles is None else obstacles,
                          clearance=0.0, separation=0.6)


STRAIGHT_2 = [[1, 8, 0], [19, 8, 9]]


def check(instance, car_1, car_2=STRAIGHT_2, scoring=Scoring.STRICT):
    return TASK.check(instance, json.dumps({"car_1": car_1, "car_2": car_2}), scoring)


def test_straight_plan_is_valid_with_makespan_cost():
    verdict = check(scene(), [[1, 2, 0], [19, 2, 9]])
    assert verdict.valid, verdict.message
    assert verdict.metrics["cost"] == 9


@pytest.mark.parametrize("car_1, code", [
    ([[1, 2, 0.5], [19, 2, 9.5]], "late_start"),
    ([[1, 2, 0], [10, 2, 5], [19, 2, 5]], "time_not_increasing"),
    ([[1.05, 2, 0], [19, 2, 9]], "start_mismatch"),
    ([[1, 2, 0], [17, 2, 9]], "goal_missed"),
    ([[1, 2, 0], [19, 2, 12.5]], "time_limit"),
    ([[1, 2, 0], [19, 2, 8]], "speed_limit"),
    ([[1, 2, 0], [1, 0.2, 1], [19, 2, 11]], "out_of_workspace"),
    ([[1, 2, 0], [10, 5, 6], [19, 2, 11]], "obstacle_collision"),
])
def test_each_rule_is_reported_with_its_code(car_1, code):
    verdict = check(scene(), car_1)
    assert not verdict.valid
    assert verdict.code == code, verdict.message
    assert "car_1" in verdict.message


def test_unknown_missing_and_empty_robots():
    inst = scene()
    assert TASK.check(inst, json.dumps({"car_1": [[1, 2, 0], [19, 2, 9]], "car_9": STRAIGHT_2})).code == "unknown_robot"
    assert TASK.check(inst, json.dumps({"car_1": [[1, 2, 0], [19, 2, 9]]})).code == "missing_robot"
    assert TASK.check(inst, json.dumps({"car_1": [], "car_2": STRAIGHT_2})).code == "empty_trajectory"


def test_corner_clip_between_waypoints_that_sampling_misses():
    # The middle segment passes the square's corner (11, 4) at 0.29 m < r = 0.3, halfway between
    # two 0.1 s samples, where the sampled distance is 0.307 m.
    h = 1 / math.sqrt(2)
    c = (11 + 0.29 * h, 4 - 0.29 * h)
    p, q = (c[0] - 3 * h, c[1] - 3 * h), (c[0] + 3 * h, c[1] + 3 * h)
    car_1 = [[1, 2, 0], [p[0], p[1], 4.25], [q[0], q[1], 7.25], [19, 2, 10.85]]
    for k in range(int(10.85 / 0.1) + 1):
        pos = position_at(car_1, k * 0.1)
        assert segment_polygon_distance(pos, pos, SQUARE) >= 0.3
    verdict = check(scene(), car_1)
    assert verdict.code == "obstacle_collision"
    assert verdict.step == 1
    assert "obstacle_1" in verdict.message and "segment 1" in verdict.message


def test_two_cars_crossing_between_waypoints_collide():
    inst = scene(goals=((18.5, 7, 19.5, 9), (18.5, 1, 19.5, 3)), obstacles={})
    car_1, car_2 = [[1, 2, 0], [19, 8, 9.5]], [[1, 8, 0], [19, 2, 9.5]]
    verdict = check(inst, car_1, car_2)
    assert verdict.code == "robot_collision"
    assert "car_1" in verdict.message and "car_2" in verdict.message
    t = float(re.search(r"t=([0-9.]+)", verdict.message).group(1))
    assert 4.0 < t < 4.75  # they meet at t = 4.75; the separation is lost before that
    # Waiting 1 s at the start lets car_2 pass behind car_1.
    late = [[1, 8, 0], [1, 8, 1.5], [19, 2, 11]]
    assert check(inst, car_1, late).valid


def test_paper_scoring_equals_strict():
    inst = scene()
    for car_1 in ([[1, 2, 0], [19, 2, 9]], [[1, 2, 0], [19, 2, 8]], [[1, 2, 0], [10, 5, 6], [19, 2, 11]]):
        assert check(inst, car_1).code == check(inst, car_1, scoring=Scoring.PAPER).code


@pytest.mark.parametrize("text", [
    "", "I cannot solve this.", "{\"car_1\": [[1, 2, 0], [19, 2", "[[1, 2, 0]]", "{\"car_1\": \"fast\"}",
    "{\"car_1\": [[1, 2]], \"car_2\": []}", "{\"car_1\": [[1, 2, \"0\"]]}", "{\"car_1\": [[1, 2, NaN]]}",
    "{\"car_1\": [[1, 2, 0]], \"car_1\": [[1, 2, 0]]}", "{\"car_1\": [[true, 2, 0]]}",
    "<<<{\"car_1\": [[-1, -2, 0], [19, 2, 9]], \"car_2\": [[1, 8, 0], [19, 8, 9]]}>>>",
])
def test_malformed_answers_are_invalid_and_never_raise(text):
    verdict = TASK.check(scene(), text)
    assert not verdict.valid
    assert verdict.code != "validator_error"


def test_duplicate_robot_names_are_reported():
    assert TASK.check(scene(), '{"car_1": [[1, 2, 0]], "car_1": [[1, 2, 0]]}').code == "duplicate_robot"


def test_parser_tolerates_fences_prose_and_python_literals():
    body = "{'car_1': [(1, 2, 0), (19, 2, 9)], 'car_2': [[1, 8, 0], [19, 8, 9]]}"
    text = f"Plan first, then:\n<<<\n```python\n{body}\n```\n>>>\nThat's all."
    assert TASK.check(scene(), text).valid


def test_prompt_example_parses_and_is_legal_in_its_own_scene():
    text = TASK.prompt(load_instances("path_racecars")[0])
    example = re.search(r"could answer (\{.*?\]\]\})", text).group(1)
    toy = MotionInstance(task="path_racecars", id="toy", tier=1, seed=0, workspace=[0, 0, 4, 4], v_max=1.0, t_max=10,
                         robots={"r1": {"start": [1, 1], "goal": [2.5, 0.5, 3.5, 1.5], "radius": 0.2}}, obstacles={},
                         clearance=0.0, separation=0.4)
    assert TASK.check(toy, example).valid
    assert "<<<" in text and "v_max" in text


def test_solver_plans_are_valid_and_bounded():
    inst = scene(goals=((18.5, 7, 19.5, 9), (18.5, 1, 19.5, 3)), starts=((1, 5), (1, 4)))
    ref = TASK.solve(inst)
    verdict = TASK.check(inst, ref.answer)
    assert verdict.valid, verdict.message
    assert ref.lower_bound <= ref.cost + 1e-9


def test_incremental_interface_builds_a_valid_plan_and_rejects_collisions():
    inst = scene(goals=((18.5, 4.5, 19.5, 5.5),), starts=((1, 5),))
    state = TASK.initial_state(inst)
    steps = []
    # Around the square by two of its corner skills (offset radius + clearance + slack), then into the goal.
    for target in [(9 - 0.35, 4 - 0.35), (11 + 0.35, 4 - 0.35), None]:
        assert not TASK.is_goal(inst, state)
        actions = [a for a in TASK.legal_actions(inst, state) if a.data["kind"] == "move"]
        if target is None:
            best = next(a for a in actions if TASK.is_goal(inst, TASK.apply_step(inst, state, [a])))
        else:
            best = min(actions, key=lambda a: math.dist(a.data["to"], target))
            assert math.dist(best.data["to"], target) < 1e-9
        state = TASK.apply_step(inst, state, [best])
        steps.append([best])
    assert TASK.is_goal(inst, state)
    assert TASK.distance_to_goal(inst, state) == 0
    assert TASK.check(inst, TASK.assemble(inst, steps)).valid
    through = TASK.legal_actions(inst, TASK.initial_state(inst))[0].model_copy(
        update={"data": {"kind": "move", "to": [12, 5]}, "text": "car_1 -> [12, 5]"})
    with pytest.raises(IllegalAction) as err:
        TASK.apply_step(inst, TASK.initial_state(inst), [through])
    assert err.value.code == "obstacle_collision"


def test_every_frozen_reference_is_valid_under_both_scorings():
    instances = load_instances("path_racecars")
    assert len(instances) == 140
    assert len({i.content_key() for i in instances}) == 140
    for inst in instances:
        for scoring in Scoring:
            verdict = TASK.check(inst, inst.reference.answer, scoring)
            assert verdict.valid, (inst.id, verdict.message)
        assert inst.reference.lower_bound <= inst.reference.cost + 1e-9


def test_tier_parameters_are_respected():
    spec = load_spec("path_racecars")
    for inst in load_instances("path_racecars"):
        params = spec.tier_params(inst.tier, RacecarTier)
        assert len(inst.robots) == params.cars and len(inst.obstacles) == params.obstacles


def test_generator_is_deterministic_and_matches_frozen_files():
    spec = load_spec("path_racecars")
    frozen = {i.id: i for i in load_instances("path_racecars")}
    for inst in load_instances("path_racecars")[::20]:
        again = TASK.generate(spec, inst.tier, inst.seed, inst.id)
        assert again.model_dump(exclude={"reference"}) == inst.model_dump(exclude={"reference"})
        assert frozen[inst.id].model_dump(exclude={"reference"}) == again.model_dump(exclude={"reference"})


@pytest.mark.slow
def test_full_regeneration_matches_frozen_files():
    frozen = {i.id: i.model_dump(exclude={"reference"}) for i in load_instances("path_racecars")}
    fresh = {i.id: i.model_dump(exclude={"reference"}) for i in generate_instances(TASK, load_spec("path_racecars"))}
    assert fresh == frozen


def test_visibility_paths_are_never_longer_than_ompl_paths():
    from csp.motion.ompl_planner import ompl_path
    from csp.motion.roadmap import VisibilityPlanner

    for inst in load_instances("path_racecars")[30::50]:
        problem = motion_problem(inst)
        vis = VisibilityPlanner(problem)
        for robot in problem.robots:
            length, path = vis.shortest_path(robot)
            other = ompl_path(problem, robot, path[-1], "RRTstar", 0.3)
            if other is not None:
                assert length <= sum(math.dist(a, b) for a, b in zip(other, other[1:], strict=False)) + 1e-9


def test_generation_rules_hold_on_every_frozen_instance():
    spec = load_spec("path_racecars")
    assert spec.version >= 2
    for inst in load_instances("path_racecars"):
        ref = inst.reference
        assert not TASK.check(inst.model_copy(update={"t_max": 1e6}), straight_answer(inst)).valid, inst.id
        assert inst.t_max == math.floor((1.25 * ref.lower_bound - 1e-9) * 100) / 100 or \
            abs(inst.t_max - 1.25 * ref.lower_bound) <= 0.0100001, inst.id
        assert ref.cost * 1.05 <= inst.t_max < 1.25 * ref.cost, inst.id
    for inst in load_instances("path_racecars")[40::9]:
        problem = motion_problem(inst)
        exact = ExactPlanner(problem)
        assert sum(exact.path(r).length for r in problem.robots) / inst.v_max > inst.t_max, inst.id


def test_single_car_references_are_proven_exactly():
    for inst in load_instances("path_racecars")[:40]:
        ref = inst.reference
        assert ref.proven and ref.cost <= ref.lower_bound * (1 + 1e-6), inst.id
        assert "tangent graph" in ref.bound_method


def test_no_plan_beats_the_bound_with_the_validator_slack():
    # Faster by 0.0999 % (inside the speed slack) and started 9 mm off (inside the start slack): still
    # valid, but the cost is measured on the plan clamped to the limits, never below the bound.
    for inst in load_instances("path_racecars")[::10]:
        plan = json.loads(inst.reference.answer)
        fast = {n: [[x, y, t / compression(w, inst.v_max)] for x, y, t in w] for n, w in plan.items()}
        verdict = TASK.check(inst, json.dumps(fast))
        assert verdict.valid, (inst.id, verdict.message)
        assert verdict.metrics["cost"] >= inst.reference.lower_bound
        if inst.reference.proven:
            assert verdict.metrics["makespan"] < inst.reference.lower_bound
        moved = {n: [[w[0][0] + 0.009, w[0][1], 0.0]] + w[1:] for n, w in fast.items()}
        verdict = TASK.check(inst, json.dumps(moved))
        if verdict.valid:
            assert verdict.metrics["cost"] >= inst.reference.lower_bound


def test_bound_is_sound_against_a_second_planner():
    for inst in load_instances("path_racecars")[45::40]:
        other = TASK.solve(inst, 0.3, planner="ompl:BITstar")
        assert other.cost >= inst.reference.lower_bound - 1e-9, inst.id


def compression(traj, v_max: float) -> float:
    """The largest time compression the speed slack (0.1 %) still accepts for this trajectory."""
    fastest = max(math.dist(a[:2], b[:2]) / (b[2] - a[2]) for a, b in zip(traj, traj[1:], strict=False)) / v_max
    return 1.000999 / max(fastest, 1.0)


def straight_answer(inst) -> str:
    plan = {}
    for name, r in inst.robots.items():
        c = ((r.goal[0] + r.goal[2]) / 2, (r.goal[1] + r.goal[3]) / 2)
        plan[name] = [[*r.start, 0], [*c, math.dist(r.start, c) / inst.v_max]]
    return json.dumps(plan)


SPELLINGS = st.sampled_from(["{w}_{n}", "{W}_{n}", "{w}_0{n}", "{w}{n}", "{w}-{n}", "{w} {n}", " {w}_{n} ",
                             "{w}_{fw}", "{fw_w}_{n}"])


def spell(name: str, pattern: str) -> str:
    word, num = name.split("_")
    full = "".join(chr(ord(c) + 0xFEE0) for c in num)
    full_word = "".join(chr(ord(c) + 0xFEE0) for c in word)
    return pattern.format(w=word, W=word.upper(), n=num, fw=full, fw_w=full_word)


@settings(max_examples=30, deadline=None)
@given(st.lists(SPELLINGS, min_size=2, max_size=2), st.sampled_from(["legal", "goal_missed", "robot_collision"]))
def test_every_spelling_of_a_robot_name_is_judged_like_the_canonical_one(patterns, kind):
    inst = scene(goals=((18.5, 1, 19.5, 3), (18.5, 7, 19.5, 9)), obstacles={})
    car_1 = [[1, 2, 0], [19, 2, 9]]
    car_2 = {"legal": STRAIGHT_2, "goal_missed": [[1, 8, 0], [17, 8, 9]],
             "robot_collision": [[1, 8, 0], [1, 2.3, 3], [19, 2.3, 12]]}[kind]
    canonical = TASK.check(inst, json.dumps({"car_1": car_1, "car_2": car_2}))
    spelled = {spell("car_1", patterns[0]): car_1, spell("car_2", patterns[1]): car_2}
    verdict = TASK.check(inst, json.dumps(spelled, ensure_ascii=False))
    assert (verdict.valid, verdict.code, verdict.metrics.get("cost")) == \
        (canonical.valid, canonical.code, canonical.metrics.get("cost"))
    assert canonical.valid == (kind == "legal")


def test_two_spellings_of_one_robot_are_a_duplicate():
    text = json.dumps({"car_1": [[1, 2, 0], [19, 2, 9]], "Car_01": [[1, 2, 0], [19, 2, 9]], "car_2": STRAIGHT_2})
    assert TASK.check(scene(), text).code == "duplicate_robot"


def test_numbers_written_as_strings_are_malformed_not_read():
    assert TASK.check(scene(), json.dumps({"car_1": [["1", 2, 0], [19, 2, 9]], "car_2": STRAIGHT_2})).code == "malformed"


def test_a_bracketed_list_in_prose_before_the_answer_is_skipped():
    text = "Speeds scale in [1, 1.05]; the plan:\n" + json.dumps({"car_1": [[1, 2, 0], [19, 2, 9]], "car_2": STRAIGHT_2})
    assert TASK.check(scene(), text).valid
