"""PNG frames and a GIF of a BoxNet-3D run from a fixed oblique camera, rendered by TinyRenderer."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from csp.tasks.boxnet3d.sim import layout
from csp.tasks.boxnet3d.sim.quiet import pybullet as p
from csp.tasks.boxnet3d.sim.scene import Scene

FRAME_SIZE = (640, 360)


def view_camera(n_arms: int) -> tuple[list[float], list[float]]:
    """View and projection matrices of a camera in front of the table, looking down at 45 degrees."""
    x0, y0, x1, y1 = layout.table_extent(n_arms)
    target = [(x0 + x1) / 2, (y0 + y1) / 2 - 0.15, 0.15]
    distance = max(1.1, 0.62 * (x1 - x0) + 0.35)
    view = p.computeViewMatrixFromYawPitchRoll(target, distance, yaw=180.0, pitch=-48.0, roll=0.0, upAxisIndex=2)
    proj = p.computeProjectionMatrixFOV(50.0, FRAME_SIZE[0] / FRAME_SIZE[1], 0.05, distance + 3.0)
    return list(view), list(proj)


def snapshot(scene: Scene) -> Image.Image:
    """The scene as an RGB image from the fixed view camera."""
    view, proj = view_camera(scene.n_arms)
    w, h = FRAME_SIZE
    _, _, rgba, _, _ = scene.client.getCameraImage(w, h, view, proj, renderer=p.ER_TINY_RENDERER,
                                                   lightDirection=[0.4, -0.6, 1.0], shadow=1)
    return Image.fromarray(np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)[:, :, :3])


class FrameRecorder:
    """Saves a PNG every `every` physics steps into `out_dir`; `finish` writes `run.gif` from them."""

    def __init__(self, scene: Scene, out_dir: Path, every: int = 24):
        self.scene = scene
        self.out_dir = Path(out_dir)
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self.every = every
        self.paths: list[Path] = []
        self._count = 0

    def on_step(self) -> None:
        self._count += 1
        if self._count % self.every == 0:
            self.capture()

    def capture(self) -> Path:
        path = self.out_dir / f"frame_{len(self.paths):05d}.png"
        snapshot(self.scene).save(path)
        self.paths.append(path)
        return path

    def finish(self, frame_ms: int = 100) -> Path | None:
        if not self.paths:
            return None
        images = [Image.open(p_).convert("P", palette=Image.Palette.ADAPTIVE) for p_ in self.paths]
        gif = self.out_dir / "run.gif"
        images[0].save(gif, save_all=True, append_images=images[1:], duration=frame_ms, loop=0)
        return gif


def render_still(scene: Scene, out: Path) -> Path:
    """One PNG of the scene as it stands."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    snapshot(scene).save(out)
    return out
