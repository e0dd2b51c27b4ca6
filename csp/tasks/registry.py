"""The task registry: families register their task classes, `get_task` builds one object per name, and
`validate_spec` types a spec with its task's models."""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Callable
from typing import Any, TypeVar

from csp.tasks.contract import (
    ClosedLoopTask,
    ConfigurableTask,
    FactTask,
    MysteryTask,
    ReplayableTask,
    StepwiseTask,
    Task,
)
from csp.tasks.models import ParameterModels, TaskSpec

TaskClassT = TypeVar("TaskClassT", bound=type[Task[Any, Any]])
_REGISTRY: dict[str, type[Task[Any, Any]]] = {}
_INSTANCES: dict[str, Task[Any, Any]] = {}  # one task object per name, so caches kept on a task live on
_DISCOVERED = False


def register(cls: TaskClassT) -> TaskClassT:
    """Class decorator: make a task available by its `name`."""
    _REGISTRY[cls.name] = cls
    return cls


# Spec-driven families (e.g. csp.tasks.pddl): one class serves many tasks found in `tasks/`, so a
# family registers how to list its task names and how to build a task by name (None if not its own).
_FAMILIES: list[tuple[Callable[[], list[str]], Callable[[str], Task[Any, Any] | None]]] = []


def register_family(names: Callable[[], list[str]], make: Callable[[str], Task[Any, Any] | None]) -> None:
    """Make every task of a spec-driven family available: `names()` lists them, `make(name)` builds one."""
    _FAMILIES.append((names, make))


def _from_family(name: str) -> Task[Any, Any] | None:
    """The task a spec-driven family builds for `name`, if one does."""
    for _names, make in _FAMILIES:
        task = make(name)
        if task is not None:
            return task
    return None


def _discover() -> None:
    # Importing every module of the package registers its tasks, so adding a task touches one module.
    global _DISCOVERED
    if _DISCOVERED:
        return
    import csp.tasks as package

    for info in pkgutil.iter_modules(package.__path__):
        if info.ispkg:  # a family is a package; the modules beside them (base, store, parsing) are shared
            importlib.import_module(f"csp.tasks.{info.name}")
    _DISCOVERED = True


def task_names() -> list[str]:
    """The built-in tasks (each a package of csp.tasks); `all_task_names` adds the spec-driven families."""
    _discover()
    return sorted(_REGISTRY)


def all_task_names() -> list[str]:
    """Every task `get_task` knows: the built-in ones and those of spec-driven families (e.g. PDDL)."""
    _discover()
    return sorted(set(_REGISTRY).union(*(names() for names, _make in _FAMILIES)))


class UnknownTask(KeyError):
    """`get_task` was asked for a name no family registers; the message lists the known ones."""

    def __str__(self) -> str:
        return str(self.args[0])


def get_task(name: str) -> Task[Any, Any]:
    """The task registered under `name`: one object per name per process."""
    task = _INSTANCES.get(name)
    if task is None:
        task = _INSTANCES[name] = _build(name)
    return task


def _build(name: str) -> Task[Any, Any]:
    """A new task object for `name`: its own package's class, else any registered family's."""
    if name not in _REGISTRY and name.isidentifier():
        # Most tasks live in a package of their own name: importing just it keeps start-up cheap
        # (sandboxed oracle programs call this), falling back to importing every task package.
        try:
            importlib.import_module(f"csp.tasks.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"csp.tasks.{name}":
                raise
    if name not in _REGISTRY:
        _discover()
    if name not in _REGISTRY:
        task = _from_family(name)
        if task is not None:
            return task
        raise UnknownTask(f"unknown task {name!r}; known tasks: {', '.join(all_task_names())}")
    return _REGISTRY[name]()


# What `offered` names for each interface a task class implements, in the order it lists them.
_INTERFACES: tuple[tuple[str, type], ...] = (
    ("stepwise", StepwiseTask), ("replay", ReplayableTask), ("closed_loop", ClosedLoopTask),
    ("mystery", MysteryTask), ("plan_facts", FactTask), ("configure", ConfigurableTask))


def offered(task: Task[Any, Any]) -> list[str]:
    """Everything `task` offers beyond the core: the interfaces its class implements, then its filled `offers` slots."""
    return [name for name, protocol in _INTERFACES if isinstance(task, protocol)] + task.offers.slots()


def validate_spec(data: dict[str, Any]) -> TaskSpec:
    """`data` (a spec's YAML mapping) as a TaskSpec whose tiers and limits are its task's own models.

    Raises UnknownTask for a task no family registers, pydantic's ValidationError for a malformed spec."""
    name = data.get("task")
    if not isinstance(name, str):
        return TaskSpec.model_validate(data)  # the field validation names the missing or malformed task
    task = get_task(name)
    return TaskSpec.model_validate(data, context=ParameterModels(task=task.name, tier=task.tier_model,
                                                                 limits=task.limits_model))
