"""csp_toolkit: a small, general planning library that generated planning programs may import.

Modules (each imports only numpy, scipy, networkx, shapely, OR-Tools or OMPL; nothing of a benchmark):

* `csp_toolkit.search`: BFS, uniform-cost, A* and IDA* over a successor function, with node limits;
* `csp_toolkit.cpsat`: OR-Tools CP-SAT for assignment, scheduling and bin packing, with a time limit;
* `csp_toolkit.assignment`: the Hungarian method (scipy) for square or rectangular cost matrices;
* `csp_toolkit.geometry`: polygons, inflation by a radius, visibility and tangent graphs, shortest
  paths, time parameterisation at a maximum speed and conflict checks between timed paths;
* `csp_toolkit.sampling`: a thin wrapper over OMPL for sampling-based planning in the plane.

Heavy libraries load when their module is first used, so `import csp_toolkit` stays cheap.
"""

from __future__ import annotations

import importlib
from typing import Any

__all__ = ["assignment", "cpsat", "geometry", "sampling", "search"]


def __getattr__(name: str) -> Any:
    # Submodules load on first use: a program using only `search` never pays for OR-Tools or OMPL.
    if name in __all__:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(name)
