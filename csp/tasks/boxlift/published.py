"""Published BoxLift: `BoxLift_dataset/BoxLift_<boxes>_<lifters>/BoxLift<index>/BoxLift.json`.

Each file is `{"boxes": [weights], "lifters": [capacities]}`; the step budget is the published
greedy estimate, as for our own instances. Tier: the spec tier with the same box and lifter counts.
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
from csp.tasks.boxlift.greedy import greedy_estimate
from csp.tasks.boxlift.models import BoxLiftInstance

TASK = "boxlift"
FOLDER = "BoxLift_dataset"
FILE = "BoxLift.json"
_CONFIG = re.compile(r"^BoxLift_(\d+)_(\d+)$")
_SAMPLE = re.compile(r"^BoxLift(\d+)$")


def _ints(data: dict, key: str) -> list[int]:
    values = data.get(key)
    if not isinstance(values, list) or not values or not all(type(v) is int and v > 0 for v in values):
        raise PublishedFormatError(f"`{key}` must be a non-empty list of positive integers")
    return values


def parse_json(text: str, instance_id: str, tier: int) -> BoxLiftInstance:
    """The instance a published BoxLift file describes; raises PublishedFormatError."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise PublishedFormatError(f"not JSON: {exc}") from exc
    if not isinstance(data, dict):
        raise PublishedFormatError("expected a JSON object with `boxes` and `lifters`")
    boxes, lifters = _ints(data, "boxes"), _ints(data, "lifters")
    if max(boxes) > sum(lifters):
        # The published step estimate never ends on such an instance; it cannot be solved at all.
        raise PublishedFormatError(f"box of weight {max(boxes)} is heavier than all lifters together")
    return BoxLiftInstance(task=TASK, id=instance_id, tier=tier, seed=SEED, boxes=boxes, lifters=lifters,
                           step_budget=greedy_estimate(boxes, lifters))


def read(root: Path, spec: TaskSpec) -> Reading:
    """Every published BoxLift instance under `root`, in file-name order."""
    reading = Reading()
    for config in entries(root / FOLDER):
        match = _CONFIG.match(config.name)
        if match is None or not config.is_dir():
            continue
        n_boxes, n_lifters = map(int, match.groups())
        tier = one_tier(spec, boxes=n_boxes, lifters=n_lifters)
        for sample in entries(config):
            index = _SAMPLE.match(sample.name)
            path = sample / FILE
            if index is None or not path.is_file():
                continue
            reading.add(path, root, lambda text: parse_json(text, f"{PREFIX}_{n_boxes}_{n_lifters}_{index[1]}", tier),
                        lambda inst: f"counts do not match the folder name {config.name}"
                        if (len(inst.boxes), len(inst.lifters)) != (n_boxes, n_lifters) else None)
    return reading
