"""Path-Drones: 2-8 disk drones cross a 10 x 6 m room through the single hole of a wall, which is too
narrow for two at once, keeping d_wall from every obstacle and d_safe between drones, within T.

Validator codes, parsing and scorings: see `csp.tasks.motion_rules` (`obstacle_collision` covers the
wall margin d_wall = `clearance`, `robot_collision` the drone margin d_safe = `separation`;
`paper` equals `strict`). Cost: makespan clamped to the validated limits. Reference: exact
tangent-graph shortest paths scheduled by prioritised space-time search (drones queue at the hole);
lower bound: the larger of the slowest drone alone and the turn-taking bound at the hole
(csp.motion.bounds). T and the generation rules: see `csp.tasks.motion_task.bind_time_limit`.
"""

from __future__ import annotations

import random

import shapely
from pydantic import BaseModel, ConfigDict

from csp.motion.bounds import gate_spacing, turn_taking_bound
from csp.motion.exact import ExactPlanner
from csp.motion.scene import place_obstacles, spaced_points
from csp.tasks.base import FamilyOffers, MysteryTask, PublishedFigures, RejectedInstance, TaskSpec, register
from csp.tasks.motion_rules import GEOM_TOL, SPEED_TOL, TIME_TOL, MotionInstance, MotionRobot, motion_problem
from csp.tasks.motion_task import MotionTask, bind_time_limit
from csp.tasks.offers import Drawing, MutationHook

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
    """One tier: number of drones and extra obstacles, hole width range (T follows from the bound)."""

    model_config = ConfigDict(extra="forbid")

    drones: int
    obstacles: int
    hole: tuple[float, float]


# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _drawing() -> Drawing:
    from csp.tasks.path_drones import drawing

    return drawing


def _mutations() -> MutationHook:
    from csp.tasks.path_drones import mutations

    return mutations.canonical_mutations


@register
class PathDrones(MotionTask, MysteryTask[MotionInstance]):
    """Drones passing one by one through the hole of a wall, keeping their margins."""

    name = "path_drones"
    title = "Path-Drones"
    offers = FamilyOffers(
        drawing=_drawing, mutations=_mutations,
        # Table I of the paper (GPT-4o), this family's row.
        published_figures=PublishedFigures(row=7, success_pct={
            "csp": 62.1, "only_question": 15.7, "code_answer": 39.3, "code_interpreter": 45.7,
            "saycan": 17.1, "hmas2": 20.7, "csp_no_complexity": 47.9, "csp_no_checker": 54.3}))
    tier_model = DroneTier
    instance_model = MotionInstance
    robot_word = "drone"

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> MotionInstance:
        params = spec.tier_params(tier, DroneTier)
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
        # Off the wall too, so inflated obstacles never merge with it (a merged pinch has no clean tangents).
        keep += [shapely.Polygon(obstacles["wall_lower"]), shapely.Polygon(obstacles["wall_upper"])]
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
            t_max=1e6, robots=robots, obstacles=obstacles, clearance=D_WALL, separation=D_SAFE)
        return bind_time_limit(self, instance)

    def mystery_vocabulary(self, instance: MotionInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["drone", "robot", "obstacle", "wall", "lower", "upper", "hole", "goal", "waypoint", "room", "fly"]

    def gate(self, instance: MotionInstance) -> tuple[list[float], float, float]:
        """The hole's centre-line segment left free for a centre (validator slack applied), its
        length and the wall's half thickness."""
        lower, upper = instance.obstacles["wall_lower"], instance.obstacles["wall_upper"]
        lo, hi = max(v[1] for v in lower), min(v[1] for v in upper)
        x0, x1 = min(v[0] for v in lower), max(v[0] for v in lower)
        m = RADIUS + instance.clearance - GEOM_TOL
        xc = (x0 + x1) / 2
        return [xc, lo + m, xc, hi - m], max(0.0, hi - lo - 2 * m), (x1 - x0) / 2

    def _turns(self, instance: MotionInstance, exact: ExactPlanner) -> tuple[float, list[str]]:
        if "turns" not in exact.memo:
            exact.memo["turns"] = self._turn_taking(instance, exact)
        return exact.memo["turns"]

    def _turn_taking(self, instance: MotionInstance, exact: ExactPlanner) -> tuple[float, list[str]]:
        problem = motion_problem(instance)
        gate, width, half = self.gate(instance)
        speed = instance.v_max * (1 + SPEED_TOL)
        releases = [exact.point_bound(r, gate) / speed - TIME_TOL for r in problem.robots]
        tails = [exact.from_rect_bound(r, gate, r.goal) / speed for r in problem.robots]
        margin = RADIUS + instance.clearance - GEOM_TOL
        spacing = gate_spacing(instance.separation - GEOM_TOL, width, half, margin) / speed
        value, order = turn_taking_bound(releases, tails, spacing)
        names = [r.name for r in problem.robots]
        # More crossing orders for the reference to try after the release order: longest tail first,
        # least slack (release minus tail) first, longest total first.
        exact.memo["more_orders"] = [
            [names[i] for i in sorted(range(len(names)), key=key)]
            for key in (lambda i: -tails[i], lambda i: releases[i] - tails[i], lambda i: -(releases[i] + tails[i]))]
        return value, [names[i] for i in order]

    def lower_bound(self, instance: MotionInstance) -> tuple[float, str]:
        """The larger of the slowest drone's exact path time and the hole's turn-taking bound."""
        single, method = super().lower_bound(instance)
        turns, _order = self._turns(instance, self.exact_planner(instance))
        if turns <= single:
            return single, method
        return turns, ("turn-taking at the hole (csp.motion.bounds): first arrivals at the hole's centre "
                       "line are at least D / v_max apart, D from the separation, hole width and wall thickness; "
                       "releases and tails are exact free distances to and from the hole; least makespan of that "
                       "one-gate schedule by dynamic programming over subsets")

    def order_hints(self, instance: MotionInstance, exact: ExactPlanner) -> list[list[str]]:
        """Drones in the order the turn-taking relaxation releases them through the hole first, then
        the relaxation's other natural crossing orders."""
        first = self._turns(instance, exact)[1]
        return [first, *exact.memo["more_orders"]]

    def prompt(self, instance: MotionInstance) -> str:
        intro = (f"{len(instance.robots)} drone(s) must fly from the left of a room, through the single hole in the "
                 "wall (obstacles wall_lower and wall_upper), to their goal regions on the right. The hole is too "
                 f"narrow for two drones at once. Safety margins: every drone's disk keeps d_wall = "
                 f"{instance.clearance:g} m from every obstacle, and drone centres stay d_safe = "
                 f"{instance.separation:g} m apart.")
        return f"{intro}\n{super().prompt(instance)}"
