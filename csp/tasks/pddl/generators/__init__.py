"""The project's own deterministic problem generators, one module per shipped domain.

A generator takes a tier's parameters and a seeded `random.Random` and returns problem text.
"""

from __future__ import annotations

import random
from collections.abc import Callable

from csp.tasks.pddl.generators import ferry, gripper, hanoi, logistics, miconic

Generator = Callable[[dict, random.Random], str]

GENERATORS: dict[str, Generator] = {
    "gripper": gripper.generate,
    "ferry": ferry.generate,
    "miconic": miconic.generate,
    "hanoi": hanoi.generate,
    "logistics": logistics.generate,
}
