"""The step-wise oracle on the path tasks follows a coordinated plan it has checked through the task's own
steps, under SayCan's one-decision-at-a-time steps and HMAS-2's whole-step proposals, and trusts no plan
that fails those checks."""

from __future__ import annotations

from csp.episode import END_STEP, by_text, history_text
from csp.oracle import coordination, steps
from csp.tasks.base import Action, get_task
from csp.tasks.store import load_instances

DRONES = get_task("path_drones")
# Tier 1, two drones: the greedy cost-to-go rule alone left them short of their goals at the step limit.
CROWDED = load_instances("path_drones")[8]


def _heuristic(instance):
    return lambda robot, p: steps._path_length(instance, robot, p) / instance.v_max


def _saycan_episode(task, instance) -> tuple[bool, int]:
    """SayCan's decisions with the oracle ranking: one action at a time, busy robots left out, `end step`."""
    state, done = task.initial_state(instance), []
    while not task.is_goal(instance, state) and len(done) < task.step_limit:
        legal = task.legal_actions(instance, state)
        partial: list[Action] = []
        while True:
            pool = [a for a in legal if a.robot not in {p.robot for p in partial}]
            texts = [a.text for a in pool] + ([END_STEP] if partial else [])
            if not pool:
                break
            ranking = steps.rank_actions(task, instance, history=history_text(done, partial), candidates=texts)
            best = texts[ranking["ranking"][0]]
            if best == END_STEP:
                break
            partial.append(by_text(pool)[best])
        if not partial:
            break
        state = task.apply_step(instance, state, partial)  # raises if the oracle led SayCan into an illegal step
        done.append(partial)
    return task.is_goal(instance, state), len(done)


def test_saycan_with_the_oracle_reaches_every_goal_within_the_step_limit():
    reached, taken = _saycan_episode(DRONES, CROWDED)
    assert reached and taken <= DRONES.step_limit


def test_hmas2_with_the_oracle_reaches_every_goal_and_every_proposal_passes_review():
    state, done = DRONES.initial_state(CROWDED), []
    while not DRONES.is_goal(CROWDED, state) and len(done) < DRONES.step_limit:
        legal = by_text(DRONES.legal_actions(CROWDED, state))
        proposal = steps.propose_step(DRONES, CROWDED, history=history_text(done), legal_actions="\n".join(legal))
        texts = proposal["step"]
        review = steps.review_step(DRONES, CROWDED, history=history_text(done), proposed_step=texts)
        assert review["reply"] == steps.AGREE
        state = DRONES.apply_step(CROWDED, state, [legal[t] for t in texts])
        done.append([legal[t] for t in texts])
    assert DRONES.is_goal(CROWDED, state)


def test_the_plan_offers_only_listed_actions_and_each_step_passes_the_task_checks_prefix_by_prefix():
    plan = coordination.coordinated(DRONES, CROWDED, _heuristic(CROWDED), DRONES.step_limit)
    assert plan is not None and len(plan) <= DRONES.step_limit
    state = DRONES.initial_state(CROWDED)
    for step in plan:
        listed = {a.text for a in DRONES.legal_actions(CROWDED, state)}
        assert step and all(a.text in listed for a in step)
        for n in range(1, len(step) + 1):
            DRONES.apply_step(CROWDED, state, step[:n])  # raises IllegalAction on a broken rule
        state = DRONES.apply_step(CROWDED, state, step)
    assert DRONES.is_goal(CROWDED, state)


def test_a_plan_whose_actions_the_task_does_not_list_is_not_trusted(monkeypatch):
    monkeypatch.setattr(coordination, "action_text", lambda robot, skill: f"{robot} teleports")
    monkeypatch.setattr(coordination, "MAX_ORDERS", 2)
    assert coordination.coordinated(DRONES, CROWDED, _heuristic(CROWDED), DRONES.step_limit) is None


def test_the_ranking_puts_the_plans_action_first_and_without_a_plan_ranks_by_the_greedy_rule(monkeypatch):
    state = DRONES.initial_state(CROWDED)
    texts = [a.text for a in DRONES.legal_actions(CROWDED, state)]
    plan = coordination.plan_for(DRONES, CROWDED, _heuristic(CROWDED), DRONES.step_limit)
    assert plan is not None
    with_plan = steps.rank_actions(DRONES, CROWDED, history=history_text([]), candidates=texts)["ranking"]
    assert texts[with_plan[0]] == plan[0][0].text
    monkeypatch.setattr(steps, "plan_for", lambda *args: None)
    greedy = steps.rank_actions(DRONES, CROWDED, history=history_text([]), candidates=texts)["ranking"]
    situation = steps._Situation(DRONES, CROWDED, history_text([]))
    key = steps._cost_to_go(DRONES, CROWDED, situation)
    first = texts[greedy[0]]
    after = DRONES.apply_step(CROWDED, state, [by_text(DRONES.legal_actions(CROWDED, state))[first]])
    assert sorted(greedy) == list(range(len(texts))) and key(first, after)[0] == 0.0  # a move that makes progress


def test_the_searchs_separation_check_agrees_with_the_geometrys_on_random_trajectories():
    import random

    from csp.geometry import first_separation_violation

    rng = random.Random(7)

    def trajectory() -> tuple[tuple[float, float, float], ...]:
        t, points = rng.choice([0.0, 0.5]), []
        for _ in range(rng.randint(1, 6)):
            points.append((round(rng.uniform(0, 4), 4), round(rng.uniform(0, 4), 4), t))
            t += rng.choice([0.5, rng.uniform(0.1, 2.0)])
        return tuple(points)

    for _ in range(3000):
        a, b = trajectory(), trajectory()
        limit, t_from = rng.uniform(0.2, 1.5), rng.choice([0.0, rng.uniform(0, 6), a[-1][2], b[0][2]])
        expected = first_separation_violation(a, b, limit, t_from=t_from) is not None
        assert coordination._violates(coordination._Track(a), coordination._Track(b, boxed=False), limit,
                                      t_from) is expected
