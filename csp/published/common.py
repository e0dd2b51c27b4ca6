"""Shared pieces of the published-format readers: the record a reader yields, errors, tier matching."""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

from csp.tasks.base import Instance, TaskSpec

InstanceT = TypeVar("InstanceT", bound=Instance)

PREFIX = "pub"
SEED = 0  # published instances were not drawn from our generators; the seed field carries no meaning


class PublishedFormatError(ValueError):
    """A published file that cannot be read as its format; the message is one line naming the file."""


@dataclass
class Found:
    """One published instance as read: the instance (no reference yet) and where it came from."""

    instance: Instance
    source: str


@dataclass
class Reading:
    """What a reader found in its folder: instances, unreadable files, and notes on quirks it handled."""

    found: list[Found] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def add(self, path: Path, root: Path, parse: Callable[[str], InstanceT],
            mismatch: Callable[[InstanceT], str | None] = lambda _inst: None) -> None:
        """Parse one published file; an unreadable file, or one whose contents contradict its
        name (`mismatch` says how), becomes an error line instead of an instance."""
        where = relative(path, root)
        try:
            inst = parse(path.read_text())
        except (PublishedFormatError, ValueError, OSError) as exc:
            self.errors.append(f"{where}: {str(exc).splitlines()[0]}")
            return
        problem = mismatch(inst)
        if problem:
            self.errors.append(f"{where}: {problem}")
            return
        self.found.append(Found(inst, where))


def entries(folder: Path) -> list[Path]:
    """The entries of a published folder in natural order, so reading is deterministic."""
    return sorted(folder.iterdir(), key=lambda p: natural_key(p.name))


def natural_key(text: str) -> list[Any]:
    """Sort key that orders embedded numbers numerically (`x_2` before `x_10`), so reading is deterministic."""
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text)]


def relative(path: Path, root: Path) -> str:
    """`path` relative to the published root, with forward slashes."""
    try:
        return path.relative_to(root).as_posix()
    except ValueError:
        return path.as_posix()


def match_tiers(spec: TaskSpec, **params: Any) -> list[int]:
    """1-based tiers of `spec` whose parameters include every given key with the given value."""
    return [k + 1 for k, tier in enumerate(spec.tiers) if all(getattr(tier, key, None) == value for key, value in params.items())]


def one_tier(spec: TaskSpec, **params: Any) -> int:
    """The single tier matching `params`; 0 when none does (a configuration outside our tiers)."""
    tiers = match_tiers(spec, **params)
    return tiers[0] if len(tiers) == 1 else 0
