"""What the planner is told: box and bowl positions from simulator state or from an RGB-D camera.

`camera` mode renders a fixed top-down RGB-D image with TinyRenderer, finds each colour by hue,
splits box pixels from bowl pixels by height, and back-projects pixels through the inverse of
the projection and view matrices into world points.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from matplotlib.colors import rgb_to_hsv
from pydantic import BaseModel

from csp.tasks.boxnet3d.models import Boxnet3dInstance, TableBowl, TableBox
from csp.tasks.boxnet3d.sim import layout
from csp.tasks.boxnet3d.sim.quiet import pybullet as p
from csp.tasks.boxnet3d.sim.scene import Scene

Perception = Literal["state", "camera"]
CAMERA_FOV = 40.0  # vertical field of view in degrees
METRES_PER_PIXEL = 0.003
HUE_TOL = 0.05  # fraction of the hue circle (18 degrees)
MIN_SATURATION = 0.5
BOX_MIN_Z = 0.6 * layout.BOX_SIZE  # a coloured pixel this high belongs to a box
BOWL_MAX_Z = layout.BOWL_HEIGHT + 0.006  # and one this low to a bowl
MIN_PIXELS = 6
BOX_SHADOW = 0.75 * layout.BOX_SIZE  # low pixels this close to a box centre are its sides


class Observation(BaseModel):
    """Perceived [x, y] of every box and bowl seen (a missing name was not seen)."""

    boxes: dict[str, list[float]]
    bowls: dict[str, list[float]]


class Camera(BaseModel):
    """A fixed pinhole camera: pybullet view and projection matrices and the image size."""

    width: int
    height: int
    view: list[float]
    projection: list[float]


def top_camera(n_arms: int) -> Camera:
    """Looks straight down at the band of regions, from high enough to see all of it."""
    x0, y0, x1, y1 = layout.table_extent(n_arms)
    w, h = (x1 - x0) + 0.2, (y1 - y0) + 0.2
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    fov = CAMERA_FOV
    dist = (h / 2) / np.tan(np.radians(fov / 2))
    view = p.computeViewMatrix([cx, cy, dist], [cx, cy, 0.0], [0.0, 1.0, 0.0])
    proj = p.computeProjectionMatrixFOV(fov, w / h, 0.05, dist + 0.5)
    return Camera(width=int(round(w / METRES_PER_PIXEL)), height=int(round(h / METRES_PER_PIXEL)),
                  view=list(view), projection=list(proj))


def capture(scene: Scene, cam: Camera) -> tuple[np.ndarray, np.ndarray]:
    """RGB (H, W, 3, uint8) and the raw depth buffer (H, W) from TinyRenderer."""
    _, _, rgba, depth, _ = scene.client.getCameraImage(cam.width, cam.height, cam.view, cam.projection,
                                                       renderer=p.ER_TINY_RENDERER, shadow=0)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(cam.height, cam.width, 4)[:, :, :3]
    return rgb, np.asarray(depth, dtype=np.float64).reshape(cam.height, cam.width)


def back_project(cam: Camera, depth: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """World [x, y, z] of pixels: NDC from pixel centre and depth, through inv(P V), divided by w."""
    # pybullet matrices are column-major; reshape(4, 4).T gives the usual row-major form.
    pv = np.asarray(cam.projection).reshape(4, 4).T @ np.asarray(cam.view).reshape(4, 4).T
    inv = np.linalg.inv(pv)
    x = (2.0 * cols + 1.0) / cam.width - 1.0
    y = 1.0 - (2.0 * rows + 1.0) / cam.height
    z = 2.0 * depth[rows, cols] - 1.0
    pts = inv @ np.stack([x, y, z, np.ones_like(x)])
    return (pts[:3] / pts[3]).T


def observe_camera(scene: Scene, cam: Camera | None = None) -> Observation:
    """Boxes and bowls found by hue segmentation of a top-down RGB-D image."""
    cam = cam or top_camera(scene.n_arms)
    rgb, depth = capture(scene, cam)
    hsv = rgb_to_hsv(rgb.astype(np.float64) / 255.0)
    inst = scene.instance
    boxes: dict[str, list[float]] = {}
    bowls: dict[str, list[float]] = {}
    for color, value in layout.COLORS.items():
        hue = float(rgb_to_hsv(np.array([[value]]))[0, 0, 0])
        dh = np.abs(hsv[:, :, 0] - hue)
        mask = (np.minimum(dh, 1.0 - dh) < HUE_TOL) & (hsv[:, :, 1] > MIN_SATURATION) & (hsv[:, :, 2] > 0.2)
        rows, cols = np.nonzero(mask)
        if len(rows) < MIN_PIXELS:
            continue
        pts = back_project(cam, depth, rows, cols)
        box = next((n for n, b in inst.boxes.items() if b.color == color), None)
        bowl = next((n for n, b in inst.bowls.items() if b.color == color), None)
        high = pts[pts[:, 2] > BOX_MIN_Z]
        centre = None
        if box is not None and len(high) >= MIN_PIXELS:
            # The top face alone: side faces seen in perspective would pull the centroid outwards.
            top = high[high[:, 2] > high[:, 2].max() - 0.01]
            centre = top[:, :2].mean(axis=0)
            boxes[box] = [round(float(v), 4) for v in centre]
        low = pts[pts[:, 2] < BOWL_MAX_Z]
        if centre is not None:  # the foot of the box's sides is not bowl
            low = low[np.linalg.norm(low[:, :2] - centre, axis=1) > BOX_SHADOW]
        if bowl is not None and len(low) >= MIN_PIXELS:
            # The box may hide the bowl's middle: the extent's midpoint is robust to that.
            lo, hi = np.percentile(low[:, :2], 1, axis=0), np.percentile(low[:, :2], 99, axis=0)
            bowls[bowl] = [round(float(v), 4) for v in (lo + hi) / 2]
    return Observation(boxes=boxes, bowls=bowls)


def observe_state(scene: Scene) -> Observation:
    """Boxes and bowls at their simulated positions."""
    boxes = {n: [round(v, 4) for v in scene.box_pose(n)[0][:2]] for n in scene.boxes}
    bowls = {n: [round(v, 4) for v in scene.client.getBasePositionAndOrientation(b)[0][:2]]
             for n, b in scene.bowls.items()}
    return Observation(boxes=boxes, bowls=bowls)


def observe(scene: Scene, mode: Perception = "state") -> Observation:
    if mode == "camera":
        return observe_camera(scene)
    if mode == "state":
        return observe_state(scene)
    raise ValueError(f"unknown perception {mode!r}; use 'state' or 'camera'")


def perceived_instance(instance: Boxnet3dInstance, obs: Observation) -> Boxnet3dInstance:
    """The instance with boxes and bowls where perception put them; an unseen box lies nowhere (outside every zone); an unseen bowl keeps its configured centre, since bowls are fixed."""
    far = [-10.0, -10.0]
    boxes = {n: TableBox(color=b.color, position=obs.boxes.get(n, far)) for n, b in instance.boxes.items()}
    bowls = {n: TableBowl(color=b.color, center=obs.bowls.get(n, b.center), radius=b.radius)
             for n, b in instance.bowls.items()}
    return instance.model_copy(update={"boxes": boxes, "bowls": bowls})
