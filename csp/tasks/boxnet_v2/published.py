"""Published BoxNet-v2: `BoxNet1_v2_dataset/question_samples_<rows>_<cols>_<i>.json`.

Each file is a list of samples (`sample_id`, `grid.rows`, `grid.cols`, `boxes`, `initial_state`,
`goal_locations`). The files are cumulative: file i holds samples 1..i+1 of its grid size, so each
distinct sample is taken once, with the index of the first file that holds it
(`pub_<rows>_<cols>_<i>`). The two 2x8 configurations wrote the same files, so they hold
whichever ran later: the tier is the last spec tier of that grid size whose box-count range
covers every sample (the published generator ran the configurations in spec order).
"""

from __future__ import annotations

import json
import re
from collections import defaultdict
from pathlib import Path
from typing import Any

from csp.published.common import PREFIX, SEED, Found, PublishedFormatError, Reading, natural_key, relative
from csp.tasks.base import TaskSpec
from csp.tasks.boxnet_v2.task import BoxnetV2Instance, BoxnetV2Tier

TASK = "boxnet_v2"
FOLDER = "BoxNet1_v2_dataset"
_FILE = re.compile(r"^question_samples_(\d+)_(\d+)_(\d+)\.json$")


def parse_sample(sample: Any, instance_id: str, tier: int) -> BoxnetV2Instance:
    """The instance one published sample describes; raises PublishedFormatError."""
    if not isinstance(sample, dict) or not isinstance(sample.get("grid"), dict):
        raise PublishedFormatError("a sample must be an object with `grid`")
    rows, cols = sample["grid"].get("rows"), sample["grid"].get("cols")
    boxes, initial, goal = sample.get("boxes"), sample.get("initial_state"), sample.get("goal_locations")
    if type(rows) is not int or type(cols) is not int:
        raise PublishedFormatError("`grid.rows` and `grid.cols` must be integers")
    if not isinstance(boxes, list) or not isinstance(initial, dict) or not isinstance(goal, dict):
        raise PublishedFormatError("a sample needs `boxes`, `initial_state` and `goal_locations`")
    if set(initial) != set(boxes) or set(goal) != set(boxes) or len(set(boxes)) != len(boxes):
        raise PublishedFormatError("`initial_state` and `goal_locations` must name exactly the `boxes`")
    try:
        inst = BoxnetV2Instance(task=TASK, id=instance_id, tier=tier, seed=SEED, rows=rows, cols=cols,
                                initial={b: initial[b] for b in boxes}, goal={b: goal[b] for b in boxes})
    except ValueError as exc:  # pydantic's first error names the broken rule
        raise PublishedFormatError(str(exc).splitlines()[-1].strip()) from exc
    if inst.initial == inst.goal:
        raise PublishedFormatError("every box already is at its goal")
    return inst


def _files(root: Path) -> dict[tuple[int, int], list[tuple[int, Path]]]:
    """The sample files per grid size, in file-index order."""
    groups: dict[tuple[int, int], list[tuple[int, Path]]] = defaultdict(list)
    for path in sorted((root / FOLDER).iterdir(), key=lambda p: natural_key(p.name)):
        match = _FILE.match(path.name)
        if match and path.is_file():
            rows, cols, index = map(int, match.groups())
            groups[(rows, cols)].append((index, path))
    return {size: sorted(files) for size, files in sorted(groups.items())}


def group_tier(spec: TaskSpec, rows: int, cols: int, box_counts: list[int]) -> int:
    """The last tier of this grid size whose box-count range covers all samples (0 if none)."""
    tiers = [spec.tier_params(k, BoxnetV2Tier) for k in range(1, len(spec.tiers) + 1)]
    fitting = [k + 1 for k, t in enumerate(tiers)
               if (t.rows, t.cols) == (rows, cols) and all(t.min_boxes <= n <= t.max_boxes for n in box_counts)]
    return fitting[-1] if fitting else 0


def read(root: Path, spec: TaskSpec) -> Reading:
    """Every distinct published BoxNet-v2 sample under `root`, once each."""
    reading = Reading()
    for (rows, cols), files in _files(root).items():
        distinct: dict[str, tuple[int, str, Any]] = {}  # sample_id -> (first file index, source, sample)
        records = 0
        for index, path in files:
            try:
                samples = json.loads(path.read_text())
            except (json.JSONDecodeError, OSError) as exc:
                reading.errors.append(f"{relative(path, root)}: not JSON: {str(exc).splitlines()[0]}")
                continue
            if not isinstance(samples, list):
                reading.errors.append(f"{relative(path, root)}: expected a list of samples")
                continue
            for position, sample in enumerate(samples):
                records += 1
                sid = str(sample.get("sample_id", position)) if isinstance(sample, dict) else str(position)
                if sid not in distinct:
                    distinct[sid] = (index, f"{relative(path, root)}#{position}", sample)
                elif distinct[sid][2] != sample:
                    reading.errors.append(f"{relative(path, root)}: {sid} differs from the {sid} of "
                                          f"{distinct[sid][1].split('#')[0]}; the first one is kept")
        counts = [len(s["boxes"]) for _, _, s in distinct.values()
                  if isinstance(s, dict) and isinstance(s.get("boxes"), list)]
        tier = group_tier(spec, rows, cols, counts)
        reading.notes.append(f"question_samples_{rows}_{cols}_*: {len(files)} file(s), cumulative: {records} sample "
                             f"records, {len(distinct)} distinct samples -> tier {tier or 'none'}")
        used: set[str] = set()
        for index, source, sample in sorted(distinct.values(), key=lambda v: (v[0], natural_key(v[1]))):
            iid = f"{PREFIX}_{rows}_{cols}_{index}"
            if iid in used:  # several new samples in one file (files that are not cumulative)
                iid = f"{iid}_{source.rsplit('#', 1)[1]}"
            used.add(iid)
            try:
                inst = parse_sample(sample, iid, tier)
            except PublishedFormatError as exc:
                reading.errors.append(f"{source}: {exc}")
                continue
            if (inst.rows, inst.cols) != (rows, cols):
                reading.errors.append(f"{source}: grid size does not match the file name")
                continue
            reading.found.append(Found(inst, source))
    return reading
