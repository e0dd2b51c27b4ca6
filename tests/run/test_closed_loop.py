"""Closed-loop tasks through the runner: the simulator asks the method for a plan whenever the
scene changes, and the oracle answers re-planning prompts for the scene as it now is."""

import json

import pytest
from runner_support import settings_for

from csp.run.evaluation import Evaluation


def test_boxnet3d_trial_replans_after_a_slip_and_succeeds(tmp_path):
    # The first action always slips, no other does: exactly one re-plan, one wasted action.
    settings = settings_for("+task=boxnet3d", "model=oracle", "ids=[t1_00]", "runner.progress=false",
                            "+task.trial.slip_prob=0.0", "+task.trial.forced_slips=[0]")
    [record] = Evaluation(settings, tmp_path).run()
    trial = record.extra["trial"]
    assert record.success_strict and record.success_paper, record.strict
    assert trial["success"] and trial["slips"] == 1 and trial["replans"] == 1
    assert record.extra["plan_calls"] == 2
    assert record.strict.metrics["cost"] == trial["actions_used"] == trial["reference_cost"] + 1
    assert record.ratio == (trial["reference_cost"] + 1) / trial["reference_cost"]
    statuses = [step["status"] for step in record.extra["trial_log"]]
    assert statuses[:2] == ["planned", "slipped"] and "error" not in statuses
    transcript = json.loads((tmp_path / "transcripts" / "t1_00.json").read_text())
    assert {step["data"]["plan_call"] for step in transcript["trace"]} == {0, 1}


def test_a_trial_whose_planner_always_fails_is_a_failed_verdict(tmp_path):
    settings = settings_for("+task=boxnet3d", "model=oracle", "ids=[t1_00]", "runner.progress=false",
                            "+task.trial.max_plans=2", "method.max_rounds=1")
    evaluation = Evaluation(settings, tmp_path)

    def refuse(**_):
        raise RuntimeError("planner down")

    evaluation.program.forward = refuse  # every planner call raises inside the trial
    [record] = evaluation.run()
    assert not record.success_strict and record.strict.code == "trial_failed"
    assert "planning limit reached (2 planner calls)" in record.strict.message
    assert [s["code"] for s in record.extra["trial_log"]] == ["planner_error", "planner_error"]


def test_each_replan_is_handed_the_scene_as_it_is_now_and_the_loop_marks_nothing():
    from csp.context import current_instance
    from csp.tasks.base import PlanRequest, get_task
    from csp.tasks.boxnet3d.sim.loop import run_trial
    from csp.tasks.store import load_instances

    task = get_task("boxnet3d")
    start = next(i for i in load_instances("boxnet3d") if i.id == "t1_00")
    scenes = []

    def planner(request: PlanRequest) -> str:
        assert current_instance() is None  # the family leaves the oracle's context to its caller
        assert request.prompt == task.prompt(request.scene)
        scenes.append(request.scene)
        return task.solve(request.scene).answer

    result = run_trial(start, planner, slip_prob=0.0, forced_slips=(0,))
    assert result.success and len(scenes) == 2 and current_instance() is None
    assert all(scene.reference is None and scene.id == start.id for scene in scenes)
    assert scenes[0].boxes == start.boxes  # nothing moved before the first plan
    assert scenes[1].boxes != scenes[0].boxes  # the slipped box lies elsewhere when the second plan is asked


def test_an_unknown_trial_option_is_refused_before_any_trial(tmp_path):
    settings = settings_for("+task=boxnet3d", "model=oracle", "ids=[t1_00]", "runner.progress=false",
                            "+task.trial.slip=0.5")  # the option is slip_prob
    with pytest.raises(ValueError, match="slip"):
        Evaluation(settings, tmp_path)
    assert not (tmp_path / "results.jsonl").exists()


def test_the_runner_marks_the_handed_scene_for_the_oracle_around_each_plan():
    from types import SimpleNamespace

    from csp.context import current_instance, evaluating
    from csp.run.closed_loop import ClosedLoop
    from csp.tasks.base import PlanRequest, get_task
    from csp.tasks.store import load_instances

    task = get_task("boxnet3d")
    start, moved = load_instances("boxnet3d")[:2]
    seen = []

    def program(question, problem):
        seen.append((current_instance(), problem, question))
        return SimpleNamespace(answer="ANSWER")

    loop = ClosedLoop(task, start, program, task.trial_options_model())
    with evaluating(start):
        answer = loop.plan(PlanRequest(scene=moved, prompt="the moved scene's prompt"))
        assert current_instance() is start  # the mark ends with the call
    assert answer == "ANSWER" and seen == [(moved, start, "the moved scene's prompt")]
