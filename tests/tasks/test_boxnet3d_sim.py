"""Behaviour of the BoxNet-3D PyBullet scene: determinism, pick-place, refusals, slips, perception, frames."""

from __future__ import annotations

import math
import random

import pytest
from PIL import Image

from csp.tasks.base import ClosedLoopTask, PlanRequest, get_task
from csp.tasks.boxnet3d.models import DONE, PickPlace, TrialOptions
from csp.tasks.boxnet3d.rules import box_zone, problem_of
from csp.tasks.boxnet3d.sim import layout
from csp.tasks.boxnet3d.sim.executor import Executor
from csp.tasks.boxnet3d.sim.frames import FRAME_SIZE
from csp.tasks.boxnet3d.sim.loop import run_trial
from csp.tasks.boxnet3d.sim.perception import observe_camera, observe_state
from csp.tasks.boxnet3d.sim.scene import Scene
from csp.tasks.boxnet3d.solver import reference_actions, solve_request
from csp.tasks.store import load_instances

FROZEN = {i.id: i for i in load_instances("boxnet3d")}
CAMERA_TOLERANCE = 0.015  # metres: camera-perceived centres against the simulator's


def first_bowl_move(inst):
    """An action that puts a box straight into its bowl, from the reference plan."""
    acts, _ = reference_actions(problem_of(inst))
    return next(a for a in acts if a.destination.startswith("bowl") and problem_of(inst).start[a.box] != DONE
                and a == next(b for b in acts if b.box == a.box))


def test_scene_is_deterministic_for_a_seed():
    inst = FROZEN["t2_00"]
    acts, _ = reference_actions(problem_of(inst))
    runs = []
    for _ in range(2):
        with Scene(inst) as sc:
            ex = Executor(sc, random.Random(7), slip_prob=0.5)
            outcomes = [ex.pick_place(a).status for a in acts[:3]]
            runs.append((outcomes, sc.steps, sc.box_positions()))
    assert runs[0] == runs[1]


def test_pick_place_moves_the_box_into_its_bowl():
    inst = FROZEN["t1_00"]
    act = first_bowl_move(inst)
    with Scene(inst) as sc:
        ex = Executor(sc, random.Random(0))
        out = ex.pick_place(act)
        assert out.status == "done", out.reason
        assert box_zone(ex.true_instance(), act.box) == DONE
        (x, y, z), _ = sc.box_pose(act.box)
        bowl = inst.bowls[act.destination]
        assert math.dist((x, y), bowl.center) < bowl.radius / 2
        assert z == pytest.approx(layout.BOWL_HEIGHT + layout.BOX_SIZE / 2, abs=0.005)  # resting on the bowl
        assert sc.at_rest()


def test_pick_outside_the_workspace_is_refused_with_a_reason():
    inst = FROZEN["t2_00"]
    p = problem_of(inst)
    box, zone = next((b, z) for b, z in sorted(p.start.items()) if z.startswith("region_1"))
    with Scene(inst) as sc:
        before, steps = sc.box_positions(), sc.steps
        out = Executor(sc, random.Random(0)).pick_place(PickPlace(arm="arm_3", box=box, destination="border_2_3"))
        assert out.status == "refused" and out.code == "box_out_of_reach"
        assert "arm_3" in out.reason and zone in out.reason
        assert sc.box_positions() == before and sc.steps == steps


def test_forced_slip_is_replanned_and_still_succeeds():
    inst = FROZEN["t2_01"]
    result = run_trial(inst, solve_request, slip_prob=0.0, forced_slips=(0,))
    assert result.success, result.reason
    assert result.slips == 1 and result.replans >= 1
    assert result.log[1].status == "slipped" and result.log[2].kind == "plan"
    assert result.actions_used >= inst.reference.cost


@pytest.mark.parametrize("instance_id", ["t1_00", "t1_01", "t1_02", "t2_00", "t2_01", "t2_02", "t3_00", "t3_01", "t3_02"])
def test_reference_planner_succeeds_in_closed_loop(instance_id):
    inst = FROZEN[instance_id]
    result = run_trial(inst, solve_request, slip_prob=0.1)
    assert result.success, result.reason
    assert result.actions_used >= inst.reference.cost
    if result.slips == 0:
        assert result.actions_used == inst.reference.cost
    assert result.replans <= result.slips + result.refusals  # a slip over its own bowl needs no re-plan
    assert result.sim_seconds > 0 and result.wall_seconds > 0


def test_camera_perception_matches_the_true_poses():
    for iid in ("t1_03", "t2_03", "t3_03"):
        inst = FROZEN[iid]
        with Scene(inst) as sc:
            act = first_bowl_move(inst)
            Executor(sc, random.Random(0)).pick_place(act)  # one box in its bowl hides the bowl's middle
            seen, true = observe_camera(sc), observe_state(sc)
            assert set(seen.boxes) == set(true.boxes) and set(seen.bowls) == set(true.bowls)
            for name, xy in true.boxes.items():
                assert math.dist(seen.boxes[name], xy) < CAMERA_TOLERANCE, (iid, name)
            for name, xy in true.bowls.items():
                assert math.dist(seen.bowls[name], xy) < CAMERA_TOLERANCE, (iid, name)


def test_camera_trial_succeeds_with_the_reference_planner():
    result = run_trial(FROZEN["t1_04"], solve_request, perception="camera", slip_prob=0.0, forced_slips=(1,))
    assert result.success and result.perception == "camera" and result.slips == 1


def test_frames_are_written(tmp_path):
    result = run_trial(FROZEN["t1_05"], solve_request, slip_prob=0.0, frames_dir=tmp_path, frame_every=240)
    assert result.success and len(result.frames) >= 3 and result.gif
    first = Image.open(result.frames[0])
    assert first.size == FRAME_SIZE and len(first.getcolors(maxcolors=1 << 20)) > 20
    assert Image.open(result.gif).n_frames == len(result.frames)


def test_bad_arguments_are_one_line_errors():
    with pytest.raises(ValueError, match="unknown perception"):
        run_trial(FROZEN["t1_00"], solve_request, perception="lidar")


def test_task_delegates_the_closed_loop():
    task = get_task("boxnet3d")
    assert isinstance(task, ClosedLoopTask)
    result = task.run_trial(FROZEN["t1_06"], solve_request, TrialOptions(slip_prob=0.0))
    assert result.success and result.actions_used == FROZEN["t1_06"].reference.cost and result.replans == 0


def test_planner_failures_end_the_trial_with_a_reason():
    def broken(_request: PlanRequest) -> str:
        raise RuntimeError("no model")

    result = run_trial(FROZEN["t1_00"], broken, max_plans=2)
    assert not result.success and result.actions_used == 0 and "planning limit" in result.reason
    assert [e.code for e in result.log] == ["planner_error", "planner_error"]
    result = run_trial(FROZEN["t1_00"], lambda _request: "pick_place(arm_2, box_red, region_1)", max_plans=2)
    assert not result.success and result.refusals == 2 and result.log[1].code == "not_a_destination"


def test_a_box_just_over_a_zone_edge_can_be_picked_from_the_neighbour():
    base = FROZEN["t2_00"]
    edge = base.zones["border_2_3"].rect[0]  # region_2 ends where border_2_3 starts
    box = sorted(base.boxes)[0]
    for dx, allowed in ((0.01, True), (0.05, False)):
        moved = {**base.boxes, box: base.boxes[box].model_copy(update={"position": [edge - dx, 0.2]})}
        others = {n: b.model_copy(update={"position": [0.1 + 0.1 * k, -0.1]}) for k, (n, b) in enumerate(moved.items())
                  if n != box}
        inst = base.model_copy(update={"boxes": {**moved, **others}})
        with Scene(inst) as sc:
            assert box_zone(inst, box) == "region_2"
            out = Executor(sc, random.Random(0)).pick_place(PickPlace(arm="arm_3", box=box, destination="border_2_3"))
            assert (out.status == "done") == allowed, out.reason
            assert allowed or out.code == "box_out_of_reach"



def test_threads_silencing_pybullet_at_once_leave_stdout_where_it_was():
    import os
    import threading

    from csp.tasks.boxnet3d.sim.quiet import silenced

    before = os.stat(1)
    first_in, second_in, first_out = threading.Event(), threading.Event(), threading.Event()

    def first() -> None:
        with silenced():
            first_in.set()
            second_in.wait(0.5)  # a silencer that lets the second in now makes it save this one's /dev/null
        first_out.set()

    def second() -> None:
        first_in.wait(5)
        with silenced():
            second_in.set()
            first_out.wait(5)  # and it leaves last, putting that /dev/null back on fd 1

    threads = [threading.Thread(target=first), threading.Thread(target=second)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    after = os.stat(1)
    assert (after.st_dev, after.st_ino) == (before.st_dev, before.st_ino)
