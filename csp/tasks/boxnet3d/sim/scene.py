"""The PyBullet world of a BoxNet-3D instance: table, zone markings, KUKA arms, boxes and bowls."""

from __future__ import annotations

import os

import pybullet_data
from pybullet_utils import bullet_client

from csp.tasks.boxnet3d.models import Boxnet3dInstance
from csp.tasks.boxnet3d.sim import layout
from csp.tasks.boxnet3d.sim.quiet import pybullet as p
from csp.tasks.boxnet3d.sim.quiet import silenced

DT = 1.0 / 240.0  # fixed physics step
ARM_URDF = "kuka_iiwa/model.urdf"
EE_LINK = 6
N_JOINTS = 7
HOME = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)  # upright: out of the top camera's view of the band
READY = (1.5708, 0.3, 0.0, -1.2, 0.0, 1.5, 0.0)  # IK seed facing the table, away from singularities
ARM_RGBA = (0.32, 0.32, 0.34, 1.0)  # grey, so the camera's colour segmentation never sees an arm
TABLE_RGBA = (0.78, 0.74, 0.68, 1.0)
REGION_RGBA = ((0.88, 0.88, 0.88, 1.0), (0.80, 0.80, 0.80, 1.0))
BORDER_RGBA = (0.55, 0.55, 0.58, 1.0)
BOX_MASS = 0.1


def display_available() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class Scene:
    """One physics world built from an instance; every call goes through its own client."""

    def __init__(self, instance: Boxnet3dInstance, gui: bool = False):
        self.instance = instance
        mode = p.GUI if gui and display_available() else p.DIRECT
        with silenced():
            self.client = bullet_client.BulletClient(connection_mode=mode)
        c = self.client
        c.setAdditionalSearchPath(pybullet_data.getDataPath())
        c.resetSimulation()
        # Same seed, same calls, same numbers: fixed step and order-independent contact pairs.
        c.setPhysicsEngineParameter(fixedTimeStep=DT, numSolverIterations=12, deterministicOverlappingPairs=1)
        c.setGravity(0, 0, -9.81)
        self.steps = 0
        self.n_arms = len(instance.arms)
        self._build_table()
        self.arms = {name: self._load_arm(spec.base) for name, spec in instance.arms.items()}
        self.bowls = {name: self._bowl(spec.center, spec.radius, spec.color) for name, spec in instance.bowls.items()}
        self.boxes = {name: self._box(spec.position, spec.color) for name, spec in instance.boxes.items()}
        self.step(60)

    # -- building ------------------------------------------------------------------------
    def _build_table(self) -> None:
        c = self.client
        x0, y0, x1, y1 = layout.table_extent(self.n_arms)
        lo, hi = (x0 - 0.15, layout.BASE_Y - 0.2), (x1 + 0.15, y1 + 0.15)
        half = [(hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, 0.02]
        centre = [(hi[0] + lo[0]) / 2, (hi[1] + lo[1]) / 2, -0.02]
        col = c.createCollisionShape(p.GEOM_BOX, halfExtents=half)
        vis = c.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=TABLE_RGBA, specularColor=[0, 0, 0])
        self.table = c.createMultiBody(0, col, vis, centre)
        c.changeDynamics(self.table, -1, lateralFriction=0.8)
        # Zone markings are visual only, so they never disturb the physics.
        for k, (_name, zone) in enumerate(self.instance.zones.items()):
            r = zone.rect
            rgba = BORDER_RGBA if zone.kind == "border" else REGION_RGBA[(k // 2) % 2]
            vis = c.createVisualShape(p.GEOM_BOX, halfExtents=[(r[2] - r[0]) / 2 - 0.002, (r[3] - r[1]) / 2 - 0.002, 0.0005],
                                      rgbaColor=rgba, specularColor=[0, 0, 0])
            c.createMultiBody(0, -1, vis, [(r[0] + r[2]) / 2, (r[1] + r[3]) / 2, 0.0005])

    def _load_arm(self, base: list[float]) -> int:
        c = self.client
        arm = c.loadURDF(ARM_URDF, [base[0], base[1], 0.0], useFixedBase=True)
        for link in range(-1, c.getNumJoints(arm)):
            c.changeVisualShape(arm, link, rgbaColor=ARM_RGBA, specularColor=[0, 0, 0])
            # Arms move kinematically and touch nothing: only the carried box meets the world.
            c.setCollisionFilterGroupMask(arm, link, 0, 0)
        self.set_joints(arm, HOME)
        return arm

    def _bowl(self, center: list[float], radius: float, color: str) -> int:
        c = self.client
        rgb = layout.COLORS[color]
        col = c.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=layout.BOWL_HEIGHT)
        vis = c.createVisualShape(p.GEOM_CYLINDER, radius=radius, length=layout.BOWL_HEIGHT,
                                  rgbaColor=[*rgb, 1.0], specularColor=[0, 0, 0])
        body = c.createMultiBody(0, col, vis, [center[0], center[1], layout.BOWL_HEIGHT / 2])
        c.changeDynamics(body, -1, lateralFriction=0.9)
        return body

    def _box(self, position: list[float], color: str) -> int:
        c = self.client
        h = layout.BOX_SIZE / 2
        col = c.createCollisionShape(p.GEOM_BOX, halfExtents=[h, h, h])
        vis = c.createVisualShape(p.GEOM_BOX, halfExtents=[h, h, h], rgbaColor=[*layout.COLORS[color], 1.0],
                                  specularColor=[0, 0, 0])
        body = c.createMultiBody(BOX_MASS, col, vis, [position[0], position[1], h + 0.001])
        c.changeDynamics(body, -1, lateralFriction=0.8, spinningFriction=0.001, rollingFriction=0.0005)
        return body

    # -- state ---------------------------------------------------------------------------
    def step(self, n: int = 1, on_step=None) -> None:
        for _ in range(n):
            self.client.stepSimulation()
            self.steps += 1
            if on_step is not None:
                on_step()

    @property
    def sim_seconds(self) -> float:
        return self.steps * DT

    def set_joints(self, arm: int, q) -> None:
        """Teleport an arm to joint angles and hold them there with its position motors."""
        c = self.client
        for j in range(N_JOINTS):
            c.resetJointState(arm, j, q[j], targetVelocity=0.0)
        c.setJointMotorControlArray(arm, list(range(N_JOINTS)), p.POSITION_CONTROL, targetPositions=list(q),
                                    forces=[500.0] * N_JOINTS)

    def joints(self, arm: int) -> list[float]:
        return [s[0] for s in self.client.getJointStates(arm, list(range(N_JOINTS)))]

    def ee_pose(self, arm: int):
        s = self.client.getLinkState(arm, EE_LINK, computeForwardKinematics=True)
        return s[4], s[5]

    def box_pose(self, name: str):
        return self.client.getBasePositionAndOrientation(self.boxes[name])

    def box_positions(self) -> dict[str, list[float]]:
        """True [x, y, z] of every box centre."""
        return {n: list(self.box_pose(n)[0]) for n in self.boxes}

    def at_rest(self, tol: float = 0.01) -> bool:
        for body in self.boxes.values():
            lin, ang = self.client.getBaseVelocity(body)
            if max(map(abs, lin)) > tol or max(map(abs, ang)) > 10 * tol:
                return False
        return True

    def settle(self, max_steps: int = 480, on_step=None) -> None:
        """Step until every box rests (checked every 12 steps), at most `max_steps`."""
        done = 0
        while done < max_steps:
            self.step(12, on_step)
            done += 12
            if self.at_rest():
                return

    def close(self) -> None:
        try:
            self.client.disconnect()
        except p.error:
            pass

    def __enter__(self) -> Scene:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
