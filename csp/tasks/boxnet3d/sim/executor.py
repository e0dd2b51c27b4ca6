"""Executes `pick_place(arm, box, destination)` in physics: checks, IK motion, grasp constraint, slips.

Arms move kinematically along IK waypoints (teleported joint by joint with a few physics steps
in between); the box is truly carried by a fixed constraint to the end effector and, on a
slip, released mid-transport so physics decides where it lands.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Sequence
from typing import Literal

import numpy as np
from pydantic import BaseModel

from csp.tasks.boxnet3d.models import DONE, OFF, PickPlace, TableBox
from csp.tasks.boxnet3d.rules import box_zone, check_action, problem_of
from csp.tasks.boxnet3d.sim import layout
from csp.tasks.boxnet3d.sim.quiet import pybullet as p
from csp.tasks.boxnet3d.sim.scene import EE_LINK, HOME, READY, Scene

LIFT_Z = 0.22  # carrying height of the end effector
EE_ABOVE_TOP = 0.05  # end-effector frame sits this far above the top face it holds
CARRY_STEP = 0.01  # metres between Cartesian waypoints while carrying
STEPS_PER_WAYPOINT = 3
PICK_MARGIN = 0.02  # an arm may pick a box this far outside its zones (perception error at an edge)
FREE_SLOT_CLEARANCE = 0.06  # a border slot is free when no box centre lies this close
DOWN = p.getQuaternionFromEuler([0.0, -math.pi, 0.0])


class Outcome(BaseModel):
    """What happened to one action."""

    status: Literal["done", "slipped", "refused"]
    code: str = "ok"
    reason: str = ""
    box_position: list[float] | None = None


class Executor:
    """Runs actions on a scene; slips are drawn from a seeded RNG (or forced by action index)."""

    def __init__(self, scene: Scene, rng: random.Random, slip_prob: float = 0.0,
                 forced_slips: set[int] | frozenset[int] = frozenset(), on_step: Callable[[], None] | None = None):
        self.scene = scene
        self.rng = rng
        self.slip_prob = slip_prob
        self.forced_slips = set(forced_slips)
        self.on_step = on_step
        self.executed = 0

    # -- legality, judged on the true poses -----------------------------------------------
    def true_instance(self):
        """The instance with every box at its simulated position."""
        inst = self.scene.instance
        boxes = {n: TableBox(color=b.color, position=[round(v, 4) for v in self.scene.box_pose(n)[0][:2]])
                 for n, b in inst.boxes.items()}
        return inst.model_copy(update={"boxes": boxes})

    def refusal(self, act: PickPlace) -> tuple[str, str] | None:
        inst = self.true_instance()
        prob = problem_of(inst)
        state = dict(prob.start)
        if act.arm in prob.reach and state.get(act.box, DONE) not in (DONE, OFF) and state[act.box] not in prob.reach[act.arm]:
            # A box a hair's breadth over a zone edge is still within the arm's physical reach; without
            # this margin a camera error of a few millimetres at an edge would be refused forever.
            xy = inst.boxes[act.box].position
            near = [z for z in prob.reach[act.arm] if _rect_distance(inst.zones[z].rect, xy) <= PICK_MARGIN]
            if near:
                state[act.box] = near[0]
        err = check_action(prob, state, act)
        if err is not None and err[0] == "no_move" and prob.start[act.box] != state[act.box]:
            err = None  # from just over the edge onto the border's drop slot is a real move
        if err is not None:
            return err
        if act.destination in inst.zones and self.free_slot(act.destination, act.box) is None:
            return "border_full", f"no free spot left on {act.destination}"
        return None

    def free_slot(self, border: str, moving: str) -> tuple[float, float] | None:
        others = [pos for n, pos in self.scene.box_positions().items() if n != moving]
        for slot in layout.border_slots(self.scene.instance.zones[border].rect):
            if all(math.dist(slot, o[:2]) > FREE_SLOT_CLEARANCE for o in others):
                return slot
        return None

    # -- execution -----------------------------------------------------------------------
    def pick_place(self, act: PickPlace, force_slip: bool | None = None) -> Outcome:
        """Execute one action (or refuse it with a reason); the arm always ends at home."""
        err = self.refusal(act)
        if err is not None:
            return Outcome(status="refused", code=err[0], reason=err[1])
        index = self.executed
        self.executed += 1
        slip = force_slip if force_slip is not None else (
            index in self.forced_slips or self.rng.random() < self.slip_prob)
        slip_at = self.rng.uniform(0.25, 0.75)  # drawn always, so slips do not shift later draws
        sc, arm = self.scene, self.scene.arms[act.arm]
        inst = sc.instance
        target: Sequence[float]
        if act.destination in inst.bowls:
            target = inst.bowls[act.destination].center
            surface = layout.BOWL_HEIGHT
        else:
            slot = self.free_slot(act.destination, act.box)
            assert slot is not None  # check_action refuses a full border before anything moves
            target = slot
            surface = 0.0
        (bx, by, bz), _ = sc.box_pose(act.box)
        top = bz + layout.BOX_SIZE / 2
        self._joint_move(arm, self._ik(arm, (bx, by, LIFT_Z), READY), 20)
        self._line(arm, (bx, by, top + EE_ABOVE_TOP), 0.02, 1)
        cid: int | None = self._grasp(arm, act.box)
        self._line(arm, (bx, by, LIFT_Z), CARRY_STEP, STEPS_PER_WAYPOINT)
        slipped = False
        if slip:
            cid = self._line(arm, (target[0], target[1], LIFT_Z), CARRY_STEP, STEPS_PER_WAYPOINT, release_at=slip_at, cid=cid)
            slipped = True
        else:
            self._line(arm, (target[0], target[1], LIFT_Z), CARRY_STEP, STEPS_PER_WAYPOINT)
            place_z = surface + layout.BOX_SIZE + 0.004 + EE_ABOVE_TOP
            self._line(arm, (target[0], target[1], place_z), CARRY_STEP, STEPS_PER_WAYPOINT)
            sc.client.removeConstraint(cid)
            sc.step(6, self.on_step)
            self._line(arm, (target[0], target[1], LIFT_Z), 0.02, 1)
        self._joint_move(arm, HOME, 20)
        sc.settle(on_step=self.on_step)
        pos = [round(v, 4) for v in sc.box_pose(act.box)[0]]
        if slipped:
            return Outcome(status="slipped", code="slipped", reason=f"{act.box} slipped from {act.arm}'s gripper and landed at "
                           f"({pos[0]:.3f}, {pos[1]:.3f})", box_position=pos)
        where = box_zone(self.true_instance(), act.box)
        return Outcome(status="done", reason=f"{act.box} now in {where}", box_position=pos)

    # -- motion primitives ----------------------------------------------------------------
    def _ik(self, arm: int, target, seed) -> list[float]:
        sc = self.scene
        saved = sc.joints(arm)
        sc.set_joints(arm, seed)
        for _ in range(4):
            q = sc.client.calculateInverseKinematics(arm, EE_LINK, target, DOWN, maxNumIterations=100,
                                                     residualThreshold=1e-5)
            sc.set_joints(arm, q)
        sc.set_joints(arm, saved)
        return list(q[:7])

    def _joint_move(self, arm: int, goal, n: int) -> None:
        start = np.array(self.scene.joints(arm))
        goal = np.array(goal)
        for k in range(1, n + 1):
            self.scene.set_joints(arm, start + (goal - start) * k / n)
            self.scene.step(1, self.on_step)

    def _line(self, arm: int, goal, spacing: float, steps: int, release_at: float | None = None,
              cid: int | None = None) -> int | None:
        """Move the end effector along a straight line, IK at every waypoint seeded by the last."""
        sc = self.scene
        start = np.array(sc.ee_pose(arm)[0])
        goal = np.array(goal, dtype=float)
        n = max(1, int(math.ceil(np.linalg.norm(goal - start) / spacing)))
        for k in range(1, n + 1):
            if release_at is not None and cid is not None and k / n >= release_at:
                sc.client.removeConstraint(cid)
                cid = None
            wp = start + (goal - start) * k / n
            for _ in range(2):
                q = sc.client.calculateInverseKinematics(arm, EE_LINK, wp.tolist(), DOWN, maxNumIterations=50,
                                                         residualThreshold=1e-5)
                sc.set_joints(arm, q)
            sc.step(steps, self.on_step)
        return cid

    def _grasp(self, arm: int, box: str) -> int:
        """Fix the box to the end effector at their current relative pose."""
        c = self.scene.client
        ee_pos, ee_orn = self.scene.ee_pose(arm)
        b_pos, b_orn = self.scene.box_pose(box)
        inv_pos, inv_orn = c.invertTransform(ee_pos, ee_orn)
        rel_pos, rel_orn = c.multiplyTransforms(inv_pos, inv_orn, b_pos, b_orn)
        cid = c.createConstraint(arm, EE_LINK, self.scene.boxes[box], -1, p.JOINT_FIXED, [0, 0, 0],
                                 rel_pos, [0, 0, 0], rel_orn, [0, 0, 0, 1])
        c.changeConstraint(cid, maxForce=200)
        self.scene.step(4, self.on_step)
        return cid


def _rect_distance(rect, xy) -> float:
    """Distance from point xy to an axis-aligned rectangle (0 inside)."""
    dx = max(rect[0] - xy[0], 0.0, xy[0] - rect[2])
    dy = max(rect[1] - xy[1], 0.0, xy[1] - rect[3])
    return math.hypot(dx, dy)
