"""Path-Racecars: 1-4 disk cars cross a 20 x 10 m track from the left edge to goal regions on the right
edge, around convex obstacles in the middle band, within v_max and a time limit.

Validator codes, parsing and scorings: see `csp.tasks.motion_rules` (unknown_robot, missing_robot,
empty_trajectory, late_start, time_not_increasing, start_mismatch, goal_missed, time_limit,
speed_limit, out_of_workspace, obstacle_collision, robot_collision; `paper` equals `strict`).
Cost: makespan of the plan clamped to the validated limits. Reference: exact tangent-graph
shortest paths (csp.geometry.tangent) scheduled by prioritised space-time search; lower bound:
each car's exact shortest path / v_max, max over cars. T and the generation rules: see
`csp.tasks.motion_task.bind_time_limit` and csp/tasks/path_racecars/README.md.
"""

from __future__ import annotations

import random

from pydantic import BaseModel, ConfigDict

from csp.motion.scene import place_obstacles, spaced_values
from csp.tasks.base import FamilyOffers, MysteryTask, PublishedFigures, RejectedInstance, TaskSpec, register
from csp.tasks.motion_rules import MotionInstance, MotionRobot
from csp.tasks.motion_task import MotionTask, bind_time_limit
from csp.tasks.offers import Drawing, MutationHook

WORKSPACE = [0.0, 0.0, 20.0, 10.0]
RADIUS = 0.3
V_MAX = 2.0
START_X = 1.0
GOAL_X = (18.5, 19.5)
GOAL_HALF_HEIGHT = 0.75
BAND = (5.0, 0.3, 15.0, 9.7)


class RacecarTier(BaseModel):
    """One tier: number of cars and obstacles, obstacle size range, least gap between obstacles (T follows from the bound)."""

    model_config = ConfigDict(extra="forbid")

    cars: int
    obstacles: int
    size: tuple[float, float]
    gap: float


# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _drawing() -> Drawing:
    from csp.tasks.path_racecars import drawing

    return drawing


def _mutations() -> MutationHook:
    from csp.tasks.path_racecars import mutations

    return mutations.canonical_mutations


@register
class PathRacecars(MotionTask, MysteryTask[MotionInstance]):
    """Racecars crossing a track of convex obstacles from the left edge to their goals on the right."""

    name = "path_racecars"
    title = "Path-Racecars"
    offers = FamilyOffers(
        drawing=_drawing, mutations=_mutations,
        # Table I of the paper (GPT-4o), this family's row.
        published_figures=PublishedFigures(row=5, success_pct={
            "csp": 59.3, "only_question": 18.6, "code_answer": 37.9, "code_interpreter": 30.0,
            "saycan": 17.1, "hmas2": 20.0, "csp_no_complexity": 53.6, "csp_no_checker": 52.1}))
    tier_model = RacecarTier
    instance_model = MotionInstance
    robot_word = "car"

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> MotionInstance:
        params = spec.tier_params(tier, RacecarTier)
        rng = random.Random(seed)
        starts = spaced_values(rng, params.cars, 1.0, 9.0, 1.5)
        goals = spaced_values(rng, params.cars, 1.0, 9.0, 2.0)
        if starts is None or goals is None:
            raise RejectedInstance("no room for the cars")
        robots = {
            f"car_{k + 1}": MotionRobot(start=[START_X, starts[k]], radius=RADIUS,
                                        goal=[GOAL_X[0], round(goals[k] - GOAL_HALF_HEIGHT, 2), GOAL_X[1],
                                              round(goals[k] + GOAL_HALF_HEIGHT, 2)])
            for k in range(params.cars)
        }
        polys = place_obstacles(rng, params.obstacles, BAND, params.size, params.gap)
        if len(polys) < params.obstacles:
            raise RejectedInstance("obstacles do not fit")
        instance = MotionInstance(
            task=self.name, id=instance_id, tier=tier, seed=seed, workspace=WORKSPACE, v_max=V_MAX,
            t_max=1e6, robots=robots, obstacles={f"obstacle_{k + 1}": p for k, p in enumerate(polys)},
            clearance=0.0, separation=2 * RADIUS)
        return bind_time_limit(self, instance)

    def mystery_vocabulary(self, instance: MotionInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["car", "racecar", "robot", "obstacle", "goal", "waypoint", "track", "drive"]

    def prompt(self, instance: MotionInstance) -> str:
        intro = (f"{len(instance.robots)} racecar(s) must drive from the left edge of a track to their goal regions "
                 "on the right edge without touching the obstacles or each other.")
        return f"{intro}\n{super().prompt(instance)}"
