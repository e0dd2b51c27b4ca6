"""Path-Drones: the wall margin in the hole, drone spacing, parsing, generator and the frozen set."""

import itertools
import json
import math

import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st

from csp.geometry import time_parameterise
from csp.motion.bounds import gate_spacing, turn_taking_bound
from csp.motion.exact import ExactPlanner
from csp.tasks.base import Scoring, get_task
from csp.tasks.motion_rules import MotionInstance, MotionRobot, motion_problem
from csp.tasks.path_drones.task import DroneTier
from csp.tasks.store import generate_instances, load_instances, load_spec

TASK = get_task("path_drones")
WALLS = {"wall_lower": [[4.9, 0.0], [5.1, 0.0], [5.1, 2.6], [4.9, 2.6]],
         "wall_upper": [[4.9, 3.4], [5.1, 3.4], [5.1, 6.0], [4.9, 6.0]]}


def room() -> MotionInstance:
    robots = {"drone_1": {"start": [2.0, 3.1], "goal": [7.7, 3.8, 8.3, 4.4], "radius": 0.15},
              "drone_2": {"start": [1.0, 3.1], "goal": [8.7, 2.8, 9.3, 3.4], "radius": 0.15}}
    return MotionInstance(task="path_drones", id="t0_00", tier=1, seed=0, workspace=[0, 0, 10, 6], v_max=2.0,
                          t_max=7.0, robots=robots, obstacles=WALLS, clearance=0.1, separation=0.5)


def answer(d1, d2) -> str:
    return json.dumps({"drone_1": d1, "drone_2": d2})


D1 = [[2.0, 3.1, 0], [6.0, 3.1, 2.0], [8.0, 3.9, 3.1]]
D2 = [[1.0, 3.1, 0], [1.0, 3.1, 0.6], [9.0, 3.1, 4.6]]


def test_queued_flight_through_the_hole_is_valid():
    verdict = TASK.check(room(), answer(D1, D2))
    assert verdict.valid, verdict.message
    assert verdict.metrics["cost"] == 4.6


def test_wall_margin_violated_in_the_hole():
    # At y = 3.2 the disk clears the wall (0.2 m > r = 0.15) but not the margin r + d_wall = 0.25 m.
    d1 = [[2.0, 3.1, 0], [4.0, 3.2, 1.2], [6.0, 3.2, 2.2], [8.0, 3.9, 3.4]]
    verdict = TASK.check(room(), answer(d1, D2))
    assert verdict.code == "obstacle_collision"
    assert "wall_upper" in verdict.message and "drone_1" in verdict.message and verdict.step == 1


def test_drones_closer_than_d_safe_collide():
    # drone_1 waits 0.3 s, so drone_2 closes to 0.4 m behind it and trails it at equal speed.
    d1 = [[2.0, 3.1, 0], [2.0, 3.1, 0.3], [6.0, 3.1, 2.3], [8.0, 3.9, 3.4]]
    d2 = [[1.0, 3.1, 0], [9.0, 3.1, 4.0]]
    assert TASK.check(room(), answer(d1, D2)).valid
    verdict = TASK.check(room(), answer(d1, d2))
    assert verdict.code == "robot_collision"
    assert "drone_1" in verdict.message and "drone_2" in verdict.message
    assert "t=0.250" in verdict.message


def test_two_drones_abreast_in_the_hole_cannot_both_keep_the_margins():
    d1 = [[2.0, 3.1, 0], [4.5, 3.25, 1.3], [5.5, 3.25, 1.8], [8.0, 3.9, 3.3]]
    d2 = [[1.0, 3.1, 0], [4.5, 2.75, 1.9], [5.5, 2.75, 2.4], [9.0, 3.1, 4.2]]
    verdict = TASK.check(room(), answer(d1, d2))
    assert verdict.code == "obstacle_collision"


def test_paper_scoring_equals_strict():
    d1 = [[2.0, 3.1, 0], [2.0, 3.1, 0.3], [6.0, 3.1, 2.3], [8.0, 3.9, 3.4]]
    for d2 in (D2, [[1.0, 3.1, 0], [9.0, 3.1, 4.0]]):
        assert TASK.check(room(), answer(d1, d2)).code == TASK.check(room(), answer(d1, d2), Scoring.PAPER).code


@pytest.mark.parametrize("text", ["", "no idea", "{\"drone_1\": [[2, 3.1, 0]", "{\"drone_1\": 5}",
                                  "{\"drone_1\": [[2, 3.1, 0]], \"drone_1\": [[2, 3.1, 0]]}", "[]"])
def test_malformed_answers_are_invalid_and_never_raise(text):
    verdict = TASK.check(room(), text)
    assert not verdict.valid and verdict.code != "validator_error"


def test_reference_solver_queues_the_drones():
    inst = room()
    ref = TASK.solve(inst)
    assert TASK.check(inst, ref.answer).valid
    assert ref.lower_bound <= ref.cost


def test_prompt_states_margins_and_answer_format():
    inst = load_instances("path_drones")[0]
    text = TASK.prompt(inst)
    assert f"d_wall = {inst.clearance:g}" in text and f"d_safe = {inst.separation:g}" in text
    assert "<<<" in text and "wall_lower" in text


def test_every_frozen_reference_is_valid_under_both_scorings():
    instances = load_instances("path_drones")
    assert len(instances) == 140
    assert len({i.content_key() for i in instances}) == 140
    for inst in instances:
        for scoring in Scoring:
            verdict = TASK.check(inst, inst.reference.answer, scoring)
            assert verdict.valid, (inst.id, verdict.message)
        assert inst.reference.lower_bound <= inst.reference.cost + 1e-9


def test_tier_parameters_are_respected():
    spec = load_spec("path_drones")
    for inst in load_instances("path_drones"):
        params = spec.tier_params(inst.tier, DroneTier)
        assert len(inst.robots) == params.drones
        assert len(inst.obstacles) == params.obstacles + 2
        lo, hi = inst.obstacles["wall_lower"][2][1], inst.obstacles["wall_upper"][0][1]
        assert params.hole[0] - 1e-9 <= hi - lo <= params.hole[1] + 1e-9
        # Too narrow for two drones abreast with their margins.
        assert hi - lo < 2 * (inst.clearance + 0.15) + inst.separation


def test_generator_is_deterministic_and_matches_frozen_files():
    spec = load_spec("path_drones")
    for inst in load_instances("path_drones")[::20]:
        again = TASK.generate(spec, inst.tier, inst.seed, inst.id)
        assert again.model_dump(exclude={"reference"}) == inst.model_dump(exclude={"reference"})


@pytest.mark.slow
def test_full_regeneration_matches_frozen_files():
    frozen = {i.id: i.model_dump(exclude={"reference"}) for i in load_instances("path_drones")}
    fresh = {i.id: i.model_dump(exclude={"reference"}) for i in generate_instances(TASK, load_spec("path_drones"))}
    assert fresh == frozen


def test_visibility_paths_are_never_longer_than_ompl_paths():
    from csp.motion.ompl_planner import ompl_path
    from csp.motion.roadmap import VisibilityPlanner

    inst = load_instances("path_drones")[70]
    problem = motion_problem(inst)
    vis = VisibilityPlanner(problem)
    for robot in problem.robots[:3]:
        length, path = vis.shortest_path(robot)
        other = ompl_path(problem, robot, path[-1], "BITstar", 0.3)
        if other is not None:
            assert length <= sum(math.dist(a, b) for a, b in zip(other, other[1:], strict=False)) + 1e-9


def test_generation_rules_hold_on_every_frozen_instance():
    assert load_spec("path_drones").version >= 2
    for inst in load_instances("path_drones"):
        ref = inst.reference
        assert not TASK.check(inst.model_copy(update={"t_max": 1e6}), straight_answer(inst)).valid, inst.id
        assert ref.cost * 1.05 <= inst.t_max < 1.25 * ref.cost, inst.id
    for inst in load_instances("path_drones")[::13]:
        problem = motion_problem(inst)
        exact = ExactPlanner(problem)
        assert sum(exact.path(r).length for r in problem.robots) / inst.v_max > inst.t_max, inst.id


def test_the_bound_sees_the_queue_at_the_hole():
    # Two drones the same distance from the hole: alone each needs L / v; together one must wait.
    robots = {"drone_1": {"start": [3.0, 2.5], "goal": [6.7, 2.2, 7.3, 2.8], "radius": 0.15},
              "drone_2": {"start": [3.0, 3.5], "goal": [6.7, 3.2, 7.3, 3.8], "radius": 0.15}}
    inst = room().model_copy(update={"robots": {n: MotionRobot(**r) for n, r in robots.items()}})
    problem = motion_problem(inst)
    exact = ExactPlanner(problem)
    single = max(exact.length_bound(r) for r in problem.robots) / inst.v_max
    bound, method = TASK.lower_bound(inst)
    assert bound > single + 0.05 and "turn-taking" in method
    together = {r.name: [[x, y, t] for x, y, t in time_parameterise(exact.drawn(r), inst.v_max)]
                for r in problem.robots}
    assert TASK.check(inst, json.dumps(together)).code == "robot_collision"
    assert TASK.solve(inst).cost >= bound


def test_bound_is_sound_against_stored_plans_and_a_second_planner():
    for inst in load_instances("path_drones")[::10]:
        verdict = TASK.check(inst, inst.reference.answer)
        assert verdict.metrics["cost"] >= inst.reference.lower_bound
    # Few drones, so OMPL's paths schedule without fail; T doubled so its slower schedule fits.
    for inst in load_instances("path_drones")[25:50:12]:
        other = TASK.solve(inst.model_copy(update={"t_max": 2 * inst.t_max}), 0.5, planner="ompl:BITstar")
        assert other.cost >= inst.reference.lower_bound - 1e-9, inst.id


def test_no_plan_beats_the_bound_with_the_validator_slack():
    for inst in load_instances("path_drones")[::14]:
        plan = json.loads(inst.reference.answer)
        fast = {n: [[x, y, t / compression(w, inst.v_max)] for x, y, t in w] for n, w in plan.items()}
        verdict = TASK.check(inst, json.dumps(fast))
        assert verdict.valid, (inst.id, verdict.message)
        assert verdict.metrics["cost"] >= inst.reference.lower_bound


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(0, 3), st.floats(0, 3)), min_size=1, max_size=5), st.floats(0, 0.5))
def test_turn_taking_bound_is_the_least_makespan_over_all_crossing_orders(jobs, spacing):
    releases, tails = [r for r, _q in jobs], [q for _r, q in jobs]
    best = math.inf
    for order in itertools.permutations(range(len(jobs))):
        t, worst = -math.inf, 0.0
        for i in order:
            t = releases[i] if t == -math.inf else max(releases[i], t + spacing)
            worst = max(worst, t + tails[i])
        best = min(best, worst)
    value, _order = turn_taking_bound(releases, tails, spacing)
    assert best - 1e-8 <= value <= best + 1e-12


def test_gate_spacing_is_the_least_distance_to_the_gate():
    # Brute force over a fine grid of free waiting points left of a 0.2 m thick wall (margin 0.25)
    # whose gate for the centre is x = 5, y in [0, 0.15]; the walls' faces are at x = 4.9.
    s, g, h, m = 0.5, 0.15, 0.1, 0.25
    want = gate_spacing(s, g, h, m)
    wall_upper = shapely.box(4.9, g + m, 5.1, 9.0)
    wall_lower = shapely.box(4.9, -9.0, 5.1, -m)
    worst = math.inf
    for ix in range(0, 161):
        for iy in range(-160, 161):
            x, y = 5.0 - ix * 0.005, g / 2 + iy * 0.005
            q = shapely.Point(x, y)
            if x >= 5.0 or wall_upper.distance(q) < m or wall_lower.distance(q) < m:
                continue
            # The robot on the gate may be anywhere on it: Q only has to clear one of its positions.
            if any(math.hypot(5.0 - x, y - yi) >= s for yi in (0.0, g / 2, g)):
                worst = min(worst, math.hypot(5.0 - x, max(0.0, y - g, -y)))
    assert want <= worst + 1e-9 and worst - want < 0.01


def straight_answer(inst) -> str:
    plan = {}
    for name, r in inst.robots.items():
        c = ((r.goal[0] + r.goal[2]) / 2, (r.goal[1] + r.goal[3]) / 2)
        plan[name] = [[*r.start, 0], [*c, math.dist(r.start, c) / inst.v_max]]
    return json.dumps(plan)


def compression(traj, v_max: float) -> float:
    """The largest time compression the speed slack (0.1 %) still accepts for this trajectory."""
    fastest = max(math.dist(a[:2], b[:2]) / (b[2] - a[2]) for a, b in zip(traj, traj[1:], strict=False)) / v_max
    return 1.000999 / max(fastest, 1.0)


@pytest.mark.parametrize("spelling", ["drone_1", "Drone-01", " DRONE1 ", "drone_\uff11", "\uff44rone 1"])
def test_drone_names_read_canonically_without_changing_the_verdict(spelling):
    legal = TASK.check(room(), json.dumps({spelling: D1, "drone_2": D2}, ensure_ascii=False))
    assert legal.valid and legal.metrics["cost"] == TASK.check(room(), answer(D1, D2)).metrics["cost"]
    crash = [[1.0, 3.1, 0], [9.0, 3.1, 4.0]]
    assert TASK.check(room(), json.dumps({spelling: D1, "drone_2": crash}, ensure_ascii=False)).code == \
        TASK.check(room(), answer(D1, crash)).code
