"""The variants a run can apply to a task's text: `plain` (unchanged) and `mystery` (renamed vocabulary)."""

from __future__ import annotations

import functools
import re
from typing import Literal

from csp.tasks.base import Instance, MysteryTask, Task
from csp.variants.lexicon import Lexicon

VariantName = Literal["plain", "mystery"]
_WORD = re.compile(r"[A-Za-z]+")


class NoVocabulary(ValueError):
    """The task does not declare the words a mystery variant renames."""


class Variant:
    """The plain variant: prompts and answers pass unchanged."""

    name: VariantName = "plain"

    def prompt(self, task: Task, instance: Instance, text: str | None = None) -> str:
        """The question for `instance` (or a plain `text` about it, e.g. a re-planning prompt)."""
        return task.prompt(instance) if text is None else text

    def to_plain(self, task: Task, instance: Instance, text: str) -> str:
        """An answer written in this variant's vocabulary, in the plain vocabulary."""
        return text

    def to_variant(self, task: Task, instance: Instance, text: str) -> str:
        """A plain answer (e.g. the reference), written in this variant's vocabulary."""
        return text

    def foreign_words(self, task: Task, instance: Instance, text: str) -> list[str]:
        """Words of `text` this variant's answers must not use (the plain vocabulary, for mystery)."""
        return []


class Mystery(Variant):
    """Entities, actions and predicates renamed to nonsense words, consistent within an instance."""

    name: VariantName = "mystery"

    def lexicon(self, task: Task, instance: Instance) -> Lexicon:
        """The instance's renaming, drawn from its task and seed so every run sees the same words."""
        return _lexicon(task, instance)

    def prompt(self, task: Task, instance: Instance, text: str | None = None) -> str:
        plain = task.prompt(instance) if text is None else text
        return self.lexicon(task, instance).to_mystery(plain)

    def to_plain(self, task: Task, instance: Instance, text: str) -> str:
        return self.lexicon(task, instance).to_plain(text)

    def to_variant(self, task: Task, instance: Instance, text: str) -> str:
        return self.lexicon(task, instance).to_mystery(text)

    def foreign_words(self, task: Task, instance: Instance, text: str) -> list[str]:
        return self.lexicon(task, instance).plain_words_in(text)


def vocabulary(task: Task, instance: Instance) -> list[str]:
    """The words a task renames in `instance` (its `mystery_vocabulary`), or NoVocabulary."""
    if not isinstance(task, MysteryTask):
        raise NoVocabulary(f"task {task.name!r} declares no mystery vocabulary (MysteryTask)")
    return list(task.mystery_vocabulary(instance))


@functools.lru_cache(maxsize=4096)
def _cached(task_name: str, key: str, words: tuple[str, ...], avoid: frozenset[str]) -> Lexicon:
    return Lexicon.draw(words, seed=key, avoid=avoid)


def _lexicon(task: Task, instance: Instance) -> Lexicon:
    words = tuple(vocabulary(task, instance))
    # Drawn words must not already occur in the question, or mapping answers back would be ambiguous.
    avoid = frozenset(w.lower() for w in _WORD.findall(task.prompt(instance)))
    return _cached(task.name, f"{task.name}:{instance.seed}", words, avoid)


VARIANTS: dict[str, Variant] = {"plain": Variant(), "mystery": Mystery()}


def get_variant(name: str) -> Variant:
    """The variant called `name` (plain or mystery)."""
    if name not in VARIANTS:
        raise ValueError(f"unknown variant {name!r}; known: {', '.join(VARIANTS)}")
    return VARIANTS[name]
