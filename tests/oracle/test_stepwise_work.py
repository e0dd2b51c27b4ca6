"""The step-wise path without repeated work, and with the same rules: the oracle's replayed histories, the
skill library's static rules decided once per point, and a motion step checked on what it changed."""

from __future__ import annotations

import random

import pytest

from csp.episode import by_text, replay
from csp.motion import skills
from csp.oracle import replays
from csp.tasks import motion_rules
from csp.tasks.base import IllegalAction, get_task
from csp.tasks.store import load_instances

DRONES = get_task("path_drones")
CARS = get_task("path_racecars")


def _walk(task, instance, steps: int, seed: int) -> list[list[str]]:
    """Action texts of a random walk of joint steps through the task's own legal actions."""
    rng = random.Random(seed)
    state, texts = task.initial_state(instance), []
    for _ in range(steps):
        legal = task.legal_actions(instance, state)
        rng.shuffle(legal)
        step, robots = [], set()
        for action in legal:
            if action.robot in robots:
                continue
            try:
                after = task.apply_step(instance, state, [*step, action])
            except IllegalAction:
                continue
            step.append(action)
            robots.add(action.robot)
            if len(step) == 2:
                break
        if not step:
            break
        state = after
        texts.append([a.text for a in step])
    return texts


class CountingTask:
    """A task whose `legal_actions` calls are counted (everything else passes through)."""

    def __init__(self, task):
        self._task, self.calls = task, 0

    def __getattr__(self, name):
        return getattr(self._task, name)

    def legal_actions(self, instance, state):
        self.calls += 1
        return self._task.legal_actions(instance, state)


@pytest.fixture(scope="module")
def drones_walk():
    instance = load_instances("path_drones")[45]  # tier 3: several drones and an obstacle beside the wall
    return instance, _walk(DRONES, instance, 6, seed=3)


def test_a_replayed_history_is_the_replay_from_scratch(drones_walk):
    instance, texts = drones_walk
    assert len(texts) == 6
    for k in (0, 3, 6):
        known = replays.replayed(DRONES, instance, texts[:k])
        state, done = replay(DRONES, instance, texts[:k])
        assert known.state == state and [list(s) for s in known.done] == done
        assert known.legal == by_text(DRONES.legal_actions(instance, state))
        passed = [DRONES.initial_state(instance)]
        for step in done:
            passed.append(DRONES.apply_step(instance, passed[-1], step))
        assert known.seen == {replays.state_key(s) for s in passed}


def test_a_longer_history_replays_only_its_new_steps(drones_walk):
    instance, texts = drones_walk
    counting = CountingTask(DRONES)
    replays.replayed(counting, instance, texts[:4])
    first = counting.calls
    replays.replayed(counting, instance, texts)
    assert first == 5 and counting.calls == first + 2  # one listing per new state, none for the known prefix


def test_a_history_with_an_illegal_step_does_not_replay_and_instances_do_not_share_entries(drones_walk):
    instance, texts = drones_walk
    assert replays.replayed(DRONES, instance, [*texts[:2], ["drone_1 -> [99.0000, 99.0000]"]]) is None
    twin = instance.model_copy()
    counting = CountingTask(DRONES)
    replays.replayed(counting, twin, texts[:3])
    assert counting.calls == 4  # the twin replays on its own


@pytest.mark.parametrize("task,index", [(DRONES, 130), (CARS, 125)])
def test_a_steps_quick_check_agrees_with_the_full_checks_of_every_robot(task, index):
    """A step is legal exactly when the full obstacle and separation checks of all robots pass on its plan."""
    instance = load_instances(task.name)[index]
    rng = random.Random(index)
    state, agreed, collided = task.initial_state(instance), 0, 0
    for _ in range(8):
        legal = task.legal_actions(instance, state)
        for _ in range(12):
            robots = rng.sample(sorted({a.robot for a in legal}), k=min(2, len({a.robot for a in legal})))
            step = [rng.choice([a for a in legal if a.robot == r]) for r in robots]
            trajs = {n: list(t) for n, t in state.items()}
            for a in step:
                trajs[a.robot] = [*trajs[a.robot], task._target_waypoint(instance, state, a)]
            full = (motion_rules._check_obstacles(instance, trajs) or motion_rules._check_separation(instance, trajs))
            try:
                task.apply_step(instance, state, step)
                quick_ok = True
            except IllegalAction as exc:
                quick_ok = exc.code not in {"obstacle_collision", "robot_collision"}
            assert quick_ok == (full is None), (step, full)
            agreed, collided = agreed + 1, collided + (full is not None)
        moves = [a for a in legal if a.data["kind"] == "move"] or legal
        state = task.apply_step(instance, state, [rng.choice(moves)])
    assert agreed == 96 and collided > 0  # the walk met steps that collide too


def test_the_library_offers_exactly_what_the_rules_allow_skill_by_skill(drones_walk):
    instance, texts = drones_walk
    state = replays.replayed(DRONES, instance, texts[:3]).state
    offered = set(skills.offered(instance, state))
    for robot in instance.robots:
        last = state[robot][-1]
        for skill in skills.library(instance, robot, (last[0], last[1])):
            direct = skill.kind == "wait" or skills._statically_allowed(instance, robot, last, skill)
            timely = skills._timely(instance, state, robot, skills._waypoint(instance, last, skill))
            assert ((robot, skill) in offered) == (direct and timely)


def test_saycan_lists_the_legal_actions_once_per_joint_step():
    """A joint step is built decision by decision from one listing of the state's legal actions."""
    import dspy
    from dspy.adapters.chat_adapter import ChatAdapter
    from dspy.utils.dummies import DummyLM

    from csp.methods.saycan import SayCan

    lift, instance = get_task("boxlift"), load_instances("boxlift")[-1]
    counting = CountingTask(lift)
    method = SayCan(counting, max_steps=1)
    with dspy.context(lm=DummyLM([{"ranking": list(range(400))}] * 20), adapter=ChatAdapter()):
        pred = method(question=lift.prompt(instance), problem=instance)
    assert len(pred.trace) >= 2 and counting.calls == 1  # two decisions or more, one listing


def test_a_candidate_checked_from_the_partials_state_is_legal_exactly_when_the_joint_step_is(drones_walk):
    """The oracle's ranking checks each candidate from the partial step's state; the joint step decides the same."""
    from csp.episode import history_text, try_step
    from csp.oracle import steps

    instance, texts = drones_walk
    known = replays.replayed(DRONES, instance, texts[:2])
    rng = random.Random(7)
    legal, checked, refused = list(known.legal.values()), 0, 0
    for _ in range(6):
        first = rng.choice(legal)
        situation = steps._Situation(DRONES, instance, history_text([list(s) for s in known.done], [first]))
        for action in legal:
            joint, error = try_step(DRONES, instance, known.state, [first, action])
            quick = steps._after(DRONES, instance, situation, known.legal, action.text)
            assert (quick is None) == (error is not None) and (quick is None or quick == joint)
            checked, refused = checked + 1, refused + (error is not None)
    assert checked > 50 and 0 < refused < checked
