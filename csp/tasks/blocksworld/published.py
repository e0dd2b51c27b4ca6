"""Published Blocksworld: `Blocksworld_dataset/<blocks>_<stacks>_<goal stacks>_<index>/blocksworld_task.txt`.

The text lists `Initial State:` and `Goal State:` sections of lines `stackK: A B C` (bottom to
top). Tier: the spec tier with the same block and initial-stack counts (3 goal stacks, as in
every tier).
"""

from __future__ import annotations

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
from csp.tasks.blocksworld.models import BlocksworldInstance, BlocksworldLimits

TASK = "blocksworld"
FOLDER = "Blocksworld_dataset"
FILE = "blocksworld_task.txt"
_DIR = re.compile(r"^(\d+)_(\d+)_(\d+)_(\d+)$")
_STACK = re.compile(r"^stack(\d+)\s*:\s*(.*)$")
_SECTIONS = {"initial state:": "initial", "goal state:": "goal"}


def parse_text(text: str, instance_id: str, tier: int) -> BlocksworldInstance:
    """The instance a published task text describes; raises PublishedFormatError."""
    stacks: dict[str, list[list[str]]] = {"initial": [], "goal": []}
    section = None
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line:
            continue
        if line.lower() in _SECTIONS:
            section = _SECTIONS[line.lower()]
            continue
        match = _STACK.match(line)
        if section is None or match is None:
            raise PublishedFormatError(f"line {number}: expected a section header or `stackK: blocks`, got {line[:60]!r}")
        if int(match[1]) != len(stacks[section]) + 1:
            raise PublishedFormatError(f"line {number}: stacks must be listed stack1, stack2, ... in order")
        stacks[section].append(match[2].split())
    initial, goal = stacks["initial"], stacks["goal"]
    if not initial or not goal:
        raise PublishedFormatError("an initial and a goal state are both needed")
    if sorted(b for s in initial for b in s) != sorted(b for s in goal for b in s):
        raise PublishedFormatError("the goal does not hold the same blocks as the initial state")
    if any(goal[len(initial):]):
        raise PublishedFormatError("the goal puts blocks on a stack the initial state does not have")
    goal = goal[: len(initial)]
    return BlocksworldInstance(task=TASK, id=instance_id, tier=tier, seed=SEED, initial=initial, goal=goal)


def read(root: Path, spec: TaskSpec) -> Reading:
    """Every published Blocksworld instance under `root`, in file-name order."""
    reading = Reading()
    goal_stacks = spec.limits_as(BlocksworldLimits).goal_stacks
    for directory in entries(root / FOLDER):
        match = _DIR.match(directory.name)
        path = directory / FILE
        if not directory.is_dir() or match is None or not path.is_file():
            continue
        blocks, stacks, goals, _index = map(int, match.groups())
        tier = one_tier(spec, blocks=blocks, stacks=stacks) if goals == goal_stacks else 0
        reading.add(path, root, lambda text: parse_text(text, f"{PREFIX}_{directory.name}", tier),
                    lambda inst: f"contents do not match the folder name {directory.name}"
                    if len(inst.blocks()) != blocks or inst.n_stacks != stacks or len(inst.goal) > goals else None)
    return reading
