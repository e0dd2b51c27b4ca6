"""Path-Drones: disk drones cross a room through the single hole of a wall, in turns."""

from csp.tasks.path_drones.task import PathDrones

__all__ = ["PathDrones"]
