"""Published BoxNet: `BoxNet1_dataset/env_pg_state_<rows>_<cols>/pg_state<index>/pg_state<index>.json`.

Each file maps every square `"<row + 0.5>_<col + 0.5>"` to the items in it (`box_<colour>`,
`target_<colour>`). Tier: the spec tier with the same rows and columns.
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
    natural_key,
    one_tier,
)
from csp.tasks.base import TaskSpec
from csp.tasks.boxnet.models import COLOURS, BoxnetInstance

TASK = "boxnet"
FOLDER = "BoxNet1_dataset"
_CONFIG = re.compile(r"^env_pg_state_(\d+)_(\d+)$")
_SAMPLE = re.compile(r"^pg_state(\d+)$")
_KEY = re.compile(r"^(\d+(?:\.\d+)?)_(\d+(?:\.\d+)?)$")
_ITEM = re.compile(rf"^(box|target)_({'|'.join(COLOURS)})$")


def parse_json(text: str, rows: int, cols: int, instance_id: str, tier: int) -> BoxnetInstance:
    """The instance a published BoxNet state file describes; raises PublishedFormatError."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise PublishedFormatError(f"not JSON: {exc}") from exc
    if not isinstance(data, dict):
        raise PublishedFormatError("expected a JSON object square -> items")
    expected = {f"{r + 0.5}_{c + 0.5}" for r in range(rows) for c in range(cols)}
    if set(data) != expected:
        raise PublishedFormatError(f"the squares are not those of a {rows}x{cols} grid")
    found: dict[str, dict[str, tuple[float, float]]] = {"box": {}, "target": {}}
    for key in sorted(data, key=natural_key):
        centre_match = _KEY.match(key)
        items = data[key]
        if centre_match is None or not isinstance(items, list):
            raise PublishedFormatError(f"square {key!r}: expected a list of items")
        centre = (float(centre_match[1]), float(centre_match[2]))
        for item in items:
            match = _ITEM.match(item) if isinstance(item, str) else None
            if match is None:
                raise PublishedFormatError(f"square {key!r}: unknown item {item!r}")
            if match[2] in found[match[1]]:
                raise PublishedFormatError(f"two items {item!r}")
            found[match[1]][match[2]] = centre
    # Colours in the fixed order the task uses, so equal problems give equal instances.
    boxes = {c: found["box"][c] for c in COLOURS if c in found["box"]}
    targets = {c: found["target"][c] for c in COLOURS if c in found["target"]}
    if set(boxes) != set(targets) or not boxes:
        raise PublishedFormatError("every colour needs exactly one box and one target")
    return BoxnetInstance(task=TASK, id=instance_id, tier=tier, seed=SEED, rows=rows, cols=cols,
                          boxes=boxes, targets=targets)


def read(root: Path, spec: TaskSpec) -> Reading:
    """Every published BoxNet instance under `root`, in file-name order."""
    reading = Reading()
    for config in entries(root / FOLDER):
        match = _CONFIG.match(config.name)
        if match is None or not config.is_dir():
            continue
        rows, cols = map(int, match.groups())
        tier = one_tier(spec, rows=rows, cols=cols)
        for sample in entries(config):
            index = _SAMPLE.match(sample.name)
            path = sample / f"{sample.name}.json"
            if index is None or not path.is_file():
                continue
            reading.add(path, root, lambda text: parse_json(text, rows, cols, f"{PREFIX}_{rows}_{cols}_{index[1]}", tier))
    return reading
