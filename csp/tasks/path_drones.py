"""Path-Drones: 2-8 disk drones cross a 10 x 6 m room through the single hole of a wall, which is too
narrow for two at once, keeping d_wall from every obstacle and d_safe between drones, within T.

Validator codes, parsing and scorings: see `csp.tasks._motion` (`obstacle_collision` covers the
wall margin d_wall = `clearance`, `robot_collision` the drone margin d_safe = `separation`;
`paper` equals `strict`). Cost: makespan. Reference: visibility-graph shortest paths scheduled by
prioritised space-time search (drones queue at the hole); lower bound: each drone's shortest
path / v_max, max over drones.
"""

from __future__ import annotations

import random

import shapely
from pydantic import BaseModel, ConfigDict

from csp.tasks._motion import MotionInstance, MotionRobot, MotionTask, with_reference
from csp.tasks._motion_scene import place_obstacles, spaced_points
from csp.tasks.base import RejectedInstance, TaskSpec, register

WORKSPACE = [0.0, 0.0, 10.0, 6.0]
RADIUS = 0.15
V_MAX = 2.0
D_WALL = 0.1
D_SAFE = 0.5
WALL_X = (4.9, 5.1)
START_AREA = (0.4, 0.4, 3.0, 5.6)
GOAL_AREA = (6.6, 0.5, 9.4, 5.5)
GOAL_HALF = 0.3


class DroneTier(BaseModel):
    """One tier: number of drones and extra obstacles, hole width range, T."""

    model_config = ConfigDict(extra="forbid")

    drones: int
    obstacles: int
    hole: tuple[float, float]
    t_max: float


@register
class PathDrones(MotionTask):
    name = "path_drones"
    instance_model = MotionInstance
    robot_word = "drone"

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> MotionInstance:
        params = DroneTier.model_validate(spec.tiers[tier - 1])
        rng = random.Random(seed)
        width = round(rng.uniform(*params.hole), 2)
        centre = round(rng.uniform(1.5, 4.5), 2)
        lo, hi = round(centre - width / 2, 3), round(centre + width / 2, 3)
        x0, x1 = WALL_X
        obstacles = {"wall_lower": [[x0, 0.0], [x1, 0.0], [x1, lo], [x0, lo]],
                     "wall_upper": [[x0, hi], [x1, hi], [x1, 6.0], [x0, 6.0]]}
        starts = spaced_points(rng, params.drones, START_AREA, 0.8)
        goals = spaced_points(rng, params.drones, GOAL_AREA, 2 * GOAL_HALF + 0.3)
        if starts is None or goals is None:
            raise RejectedInstance("no room for the drones")
        # Extra obstacles stay off the hole's mouth and the start and goal areas' drones.
        keep = [shapely.Point(x0 - 0.2, centre).buffer(1.2), shapely.Point(x1 + 0.2, centre).buffer(1.2)]
        keep += [shapely.Point(p).buffer(RADIUS + D_WALL + 0.15) for p in starts]
        keep += [shapely.box(g[0] - GOAL_HALF, g[1] - GOAL_HALF, g[0] + GOAL_HALF, g[1] + GOAL_HALF) for g in goals]
        left = place_obstacles(rng, (params.obstacles + 1) // 2, (0.6, 0.3, 4.4, 5.7), (0.4, 0.9), 0.6, keep)
        right = place_obstacles(rng, params.obstacles // 2, (5.6, 0.3, 9.4, 5.7), (0.4, 0.9), 0.6, keep)
        polys = left + right
        if len(polys) < params.obstacles:
            raise RejectedInstance("obstacles do not fit")
        obstacles |= {f"obstacle_{k + 1}": p for k, p in enumerate(polys)}
        robots = {
            f"drone_{k + 1}": MotionRobot(start=list(starts[k]), radius=RADIUS,
                                          goal=[round(goals[k][0] - GOAL_HALF, 2), round(goals[k][1] - GOAL_HALF, 2),
                                                round(goals[k][0] + GOAL_HALF, 2), round(goals[k][1] + GOAL_HALF, 2)])
            for k in range(params.drones)
        }
        instance = MotionInstance(
            task=self.name, id=instance_id, tier=tier, seed=seed, workspace=WORKSPACE, v_max=V_MAX,
            t_max=params.t_max, robots=robots, obstacles=obstacles, clearance=D_WALL, separation=D_SAFE)
        return with_reference(self, instance)

    def mystery_vocabulary(self, instance: MotionInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["drone", "robot", "obstacle", "wall", "lower", "upper", "hole", "goal", "waypoint", "room", "fly"]

    def prompt(self, instance: MotionInstance) -> str:
        intro = (f"{len(instance.robots)} drone(s) must fly from the left of a room, through the single hole in the "
                 "wall (obstacles wall_lower and wall_upper), to their goal regions on the right. The hole is too "
                 f"narrow for two drones at once. Safety margins: every drone's disk keeps d_wall = "
                 f"{instance.clearance:g} m from every obstacle, and drone centres stay d_safe = "
                 f"{instance.separation:g} m apart.")
        return f"{intro}\n{super().prompt(instance)}"
