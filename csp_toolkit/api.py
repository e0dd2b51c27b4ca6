"""The toolkit's API as text, one line per public function, generated from signatures and docstrings."""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable
from typing import Any

MODULES = ("search", "cpsat", "assignment", "geometry", "sampling")


def _signature(fn: Callable[..., Any]) -> str:
    params = []
    for p in inspect.signature(fn).parameters.values():
        if p.kind is p.KEYWORD_ONLY and "*" not in params:
            params.append("*")
        params.append(p.name if p.default is p.empty else f"{p.name}={p.default!r}")
    return ", ".join(params)


def api_lines() -> list[str]:
    """`module.function(params): first docstring line` for every public function of every module."""
    lines = []
    for name in MODULES:
        module = importlib.import_module(f"csp_toolkit.{name}")
        for attr, fn in vars(module).items():
            if attr.startswith("_") or not inspect.isfunction(fn) or fn.__module__ != module.__name__:
                continue
            doc = (inspect.getdoc(fn) or "").splitlines()
            lines.append(f"{name}.{attr}({_signature(fn)}): {doc[0] if doc else ''}")
    return lines


def api_text() -> str:
    """The API listing as one block of text (module docstrings' first lines as headings)."""
    out = []
    for name in MODULES:
        module = importlib.import_module(f"csp_toolkit.{name}")
        out.append(f"# csp_toolkit.{name}: {(module.__doc__ or '').splitlines()[0]}")
        out.extend(line for line in api_lines() if line.startswith(name + "."))
    return "\n".join(out)
