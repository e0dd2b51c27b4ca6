"""The methods by name: each method class registers itself with `@register_method(kind)`."""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Callable
from typing import TYPE_CHECKING, TypeVar

if TYPE_CHECKING:  # imported by every method module; DSPy itself is loaded by the methods
    import dspy

M = TypeVar("M", bound="type[dspy.Module]")

_REGISTRY: dict[str, type[dspy.Module]] = {}
_DISCOVERED = False


def register_method(kind: str) -> Callable[[M], M]:
    """Class decorator: make a method available under `kind` (what a conf/method entry's `kind` names)."""

    def register(cls: M) -> M:
        if _REGISTRY.get(kind, cls) is not cls:
            raise ValueError(f"two methods register the kind {kind!r}: {_REGISTRY[kind].__name__} and {cls.__name__}")
        _REGISTRY[kind] = cls
        return cls

    return register


def _discover() -> None:
    """Import every module of csp.methods once, so each method's decorator has run."""
    global _DISCOVERED
    if _DISCOVERED:
        return
    import csp.methods as package

    for info in pkgutil.iter_modules(package.__path__):
        importlib.import_module(f"csp.methods.{info.name}")
    _DISCOVERED = True


def method_names() -> list[str]:
    """Every registered method kind, sorted."""
    _discover()
    return sorted(_REGISTRY)


class UnknownMethod(KeyError):
    """A method kind nobody registered; shown in one line."""

    def __str__(self) -> str:
        return str(self.args[0])


def method_class(kind: str) -> type[dspy.Module]:
    """The class registered under `kind`."""
    if kind not in _REGISTRY:
        _discover()
    if kind not in _REGISTRY:
        raise UnknownMethod(f"unknown method kind {kind!r}; known: {', '.join(method_names())}")
    return _REGISTRY[kind]
