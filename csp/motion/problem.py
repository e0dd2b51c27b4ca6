"""The planner-side view of a motion instance: disks with start points and goal rectangles among polygons."""

from __future__ import annotations

from dataclasses import dataclass, field

Trajectory = list[tuple[float, float, float]]

# Planned paths keep this much more than required from obstacles and other robots, so answers
# rounded to 4 decimals still pass the exact validator.
PLAN_MARGIN = 2e-3


@dataclass(frozen=True)
class RobotSpec:
    """One disk robot: name, start centre, goal rectangle [xmin, ymin, xmax, ymax] and radius."""

    name: str
    start: tuple[float, float]
    goal: tuple[float, float, float, float]
    radius: float


@dataclass(frozen=True)
class MotionProblem:
    """Everything a motion planner needs; built from a Path-Racecars or Path-Drones instance."""

    workspace: tuple[float, float, float, float]
    obstacles: dict[str, list[tuple[float, float]]]
    robots: list[RobotSpec]
    v_max: float
    t_max: float
    clearance: float
    separation: float
    extra: dict[str, float] = field(default_factory=dict)

    def margin(self, robot: RobotSpec) -> float:
        """How far the robot's centre must stay from every obstacle."""
        return robot.radius + self.clearance
