"""A task seen through a variant for one instance: renamed prompt, answers mapped back before parsing."""

from __future__ import annotations

import inspect
from typing import Any

from csp.tasks.base import Instance, ParseError, Plan, ReplayableTask, Scoring, StepwiseTask, Task, Verdict
from csp.tasks.parsing import extract_answer
from csp.variants.base import Variant

# The methods of the step-wise interfaces (read from their protocols, so a new one is covered at once).
STEPWISE = frozenset(name for protocol in (StepwiseTask, ReplayableTask) for name, member in vars(protocol).items()
                     if not name.startswith("_") and inspect.isfunction(member))


class VariantUnsupported(ValueError):
    """A method needs a part of the task a variant does not rename."""


class VariantTask:
    """Behaves as `task` for methods and the runner, but speaks the variant's vocabulary for `instance`.

    Parsing rejects an answer that uses plain-vocabulary words (code `plain_vocabulary`): a mystery
    answer is written in the mystery words, so a plain spelling is not a reading of it.
    """

    def __init__(self, task: Task, instance: Instance, variant: Variant):
        self.task = task
        self.instance = instance
        self.variant = variant

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__") or name in {"task", "instance", "variant"}:
            raise AttributeError(name)  # copies are made before __init__ runs: no recursion into self.task
        if name in STEPWISE:
            # The step-wise interface speaks in the task's own action texts; a variant renames only the
            # question and answers, so a step-wise method would see both vocabularies at once.
            raise VariantUnsupported(f"the {self.variant.name} variant renames question and answer text only; "
                                     f"step-wise methods (Task.{name}) are not supported")
        return getattr(self.task, name)

    def prompt(self, instance: Instance, text: str | None = None) -> str:
        """The variant's question (or a plain text about the instance, renamed)."""
        return self.variant.prompt(self.task, instance, text)

    def to_plain(self, text: str) -> str:
        """An answer in the variant's vocabulary, in the plain one."""
        return self.variant.to_plain(self.task, self.instance, text)

    def to_variant(self, text: str) -> str:
        """A plain answer in the variant's vocabulary."""
        return self.variant.to_variant(self.task, self.instance, text)

    def _foreign(self, text: str) -> ParseError | None:
        try:
            body = extract_answer(text)
        except ValueError:
            return None  # the task's own parser reports an unreadable answer
        words = self.variant.foreign_words(self.task, self.instance, body)
        if words:
            return ParseError(code="plain_vocabulary",
                              message=f"the answer uses words outside the question's vocabulary: {', '.join(words[:5])}")
        return None

    def parse(self, text: str) -> Plan | ParseError:
        """Parse an answer written in the variant's vocabulary into the plain plan."""
        return self._foreign(text) or self.task.parse(self.to_plain(text))

    def check(self, instance: Instance, text: str, scoring: Scoring = Scoring.STRICT) -> Verdict:
        """The task's verdict on the answer mapped back, with the plain cost and reference ratio."""
        foreign = self._foreign(text if isinstance(text, str) else str(text))
        if foreign is not None:
            return Verdict.fail(foreign.code, foreign.message)
        return self.task.check(instance, self.to_plain(text), scoring)

    def format_answer(self, instance: Instance, plan: Plan) -> str:
        """A plan as answer text in the variant's vocabulary."""
        return self.to_variant(self.task.format_answer(instance, plan))


def view_of(task: Task, instance: Instance, variant: str) -> Task | VariantTask:
    """`task` itself for the plain variant, else the task as the variant shows it for `instance`."""
    from csp.variants.base import get_variant

    return task if variant == "plain" else VariantTask(task, instance, get_variant(variant))
