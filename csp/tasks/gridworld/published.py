"""Published Gridworld: `GridWorld1_dataset/gridworld_sample_<rows>x<cols>_<index>.json`.

Each file is one sample: `grid.rows`, `grid.cols`, `obstacles`, `goals` and `initial_robot`
(cells `C{r},{c}`, 1-based). Tier: the spec tier with the same rows, columns, goal and obstacle
counts. Two published 5x5 configurations wrote the same file names; the files hold the later one
(6 goals, 8 obstacles), so the other 5x5 tier gets no published instances.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from csp.published.common import (
    PREFIX,
    SEED,
    PublishedFormatError,
    Reading,
    entries,
    one_tier,
)
from csp.tasks.base import TaskSpec
from csp.tasks.gridworld.task import GridworldInstance, parse_cell

TASK = "gridworld"
FOLDER = "GridWorld1_dataset"
_FILE = re.compile(r"^gridworld_sample_(\d+)x(\d+)_(\d+)\.json$")


def _cells(value: object, what: str, rows: int, cols: int) -> list[str]:
    cells = value if isinstance(value, list) else None
    if cells is None or not all(isinstance(c, str) for c in cells):
        raise PublishedFormatError(f"`{what}` must be a list of cell names")
    for cell in cells:
        rc = parse_cell(cell)
        if rc is None or not (1 <= rc[0] <= rows and 1 <= rc[1] <= cols):
            raise PublishedFormatError(f"`{what}`: {cell!r} is not a cell of the {rows}x{cols} grid")
    if len(set(cells)) != len(cells):
        raise PublishedFormatError(f"`{what}` repeats a cell")
    return cells


def parse_json(text: str, instance_id: str, spec: TaskSpec | None = None) -> GridworldInstance:
    """The instance a published Gridworld sample describes (tier from `spec`, else 0)."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise PublishedFormatError(f"not JSON: {exc}") from exc
    grid = data.get("grid") if isinstance(data, dict) else None
    rows, cols = (grid.get("rows"), grid.get("cols")) if isinstance(grid, dict) else (None, None)
    if type(rows) is not int or type(cols) is not int or rows < 1 or cols < 1:
        raise PublishedFormatError("expected an object with `grid.rows` and `grid.cols`")
    obstacles = _cells(data.get("obstacles"), "obstacles", rows, cols)
    goals = _cells(data.get("goals"), "goals", rows, cols)
    (start,) = _cells([data.get("initial_robot")], "initial_robot", rows, cols)
    if start in obstacles or set(goals) & set(obstacles):
        raise PublishedFormatError("the start or a goal is an obstacle")
    tier = one_tier(spec, rows=rows, cols=cols, goals=len(goals), obstacles=len(obstacles)) if spec else 0
    # The published lists keep their order, so the prompt lists goals as the published prompt did.
    return GridworldInstance(task=TASK, id=instance_id, tier=tier, seed=SEED, rows=rows, cols=cols,
                             obstacles=obstacles, goals=goals, start=start)


def read(root: Path, spec: TaskSpec) -> Reading:
    """Every published Gridworld instance under `root`, in file-name order."""
    reading = Reading()
    for path in entries(root / FOLDER):
        match = _FILE.match(path.name)
        if match is None or not path.is_file():
            continue
        rows, cols, index = map(int, match.groups())
        reading.add(path, root, lambda text: parse_json(text, f"{PREFIX}_{rows}x{cols}_{index}", spec),
                    lambda inst: "grid size does not match the file name"
                    if (inst.rows, inst.cols) != (rows, cols) else None)
    return reading
