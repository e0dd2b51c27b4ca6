"""Shared by the method tests: one method run on a task's first instance with the oracle, as the run does it."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter

from csp.context import evaluating
from csp.lm import ModelConfig, build_lm
from csp.methods import build_method
from csp.tasks.base import get_task
from csp.tasks.store import load_instances

ORACLE = ModelConfig(id="oracle", provider="oracle", name="oracle")


@pytest.fixture
def oracle_verdict() -> Callable[[str, str], tuple[Any, Any, Any]]:
    """`(kind, task_name) -> (result, verdict, instance)`: the method built as a run builds it, told no instances."""
    def run(kind: str, task_name: str) -> tuple[Any, Any, Any]:
        task, instance = get_task(task_name), load_instances(task_name)[0]
        program = build_method({"name": kind}, task)
        with dspy.context(lm=build_lm(ORACLE, task=task, instances=[]), adapter=ChatAdapter()), evaluating(instance):
            result = program(question=task.prompt(instance), problem=instance)
        return result, task.check(instance, result.answer), instance
    return run
