"""The method's label in results and reports: its implementation and every setting that changes its behaviour."""

from __future__ import annotations

import functools
from collections.abc import Set as AbstractSet
from typing import Any

from csp.conf import RUN_KEYS
from csp.run.compose import group_options, method_entry

__all__ = ["RUN_KEYS", "UPPER_BOUND", "UPPER_BOUND_SETTINGS", "changed_settings", "method_defaults", "method_label"]

# Settings that feed the task's ground truth to the method: the result is an upper bound, not a method.
UPPER_BOUND_SETTINGS: dict[str, Any] = {"checker": "validator"}
UPPER_BOUND = "upper bound: validator feedback"


def _flat(data: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in data.items():
        if isinstance(value, dict):
            out.update(_flat(value, f"{prefix}{key}."))
        else:
            out[f"{prefix}{key}"] = value
    return out


def _spell(value: Any) -> str:
    """A value as it is written on the command line (true, 0.5, [1, 2])."""
    if isinstance(value, bool):
        return str(value).lower()
    return "null" if value is None else str(value)


@functools.cache
def method_defaults(kind: str) -> dict[str, Any]:
    """The settings of a method implementation left alone: its constructor's defaults, then its own config
    (read once per process; callers must not change the dict)."""
    import inspect

    from csp.methods.registry import method_class, method_names

    defaults: dict[str, Any] = {}
    if kind in method_names():
        for name, param in inspect.signature(method_class(kind).__init__).parameters.items():
            if param.default is not inspect.Parameter.empty:
                defaults[name] = param.default
    defaults.update(method_entry(kind))
    return _flat({k: v for k, v in defaults.items() if k not in RUN_KEYS})


def changed_settings(config: dict[str, Any], *, ignore: AbstractSet[str] = frozenset()) -> dict[str, Any]:
    """The settings of a method config that differ from its implementation's defaults, flattened."""
    kind = str(config.get("kind") or config.get("name"))
    base = method_defaults(kind)
    mine = _flat({k: v for k, v in config.items() if k not in RUN_KEYS})
    return {k: v for k, v in sorted(mine.items()) if k not in ignore and (k not in base or base[k] != v)}


@functools.cache
def _named_variants(kind: str) -> dict[str, dict[str, Any]]:
    """Each conf/method entry of this implementation by name, with the settings it changes."""
    variants = {}
    for name in group_options("method"):
        data = method_entry(name)
        if str(data.get("kind") or data.get("name")) == kind:
            variants[str(data.get("name", name))] = changed_settings(data)
    return variants


def method_label(config: dict[str, Any], *, program_tag: str | None = None, ignore: AbstractSet[str] = frozenset()) -> str:
    """The method as results and reports name it: every setting that changes its behaviour is in it.

    A config whose changed settings are exactly those of a named conf/method entry takes that name
    (`method=csp method.use_checker=false` is `csp_no_checker`); any other change is spelled out after
    the implementation's name (`csp[max_rounds=1,use_checker=false]`). A loaded program adds
    `program=<optimiser>@<hash>`; feeding the validator to the method marks the label an upper bound.
    """
    kind = str(config.get("kind") or config.get("name"))
    changed = changed_settings(config, ignore=ignore)
    named = [name for name, settings in _named_variants(kind).items()
             if {k: v for k, v in settings.items() if k not in ignore} == changed]
    if named:
        label = kind if kind in named else named[0]
    else:
        label = kind + ("[" + ",".join(f"{k}={_spell(v)}" for k, v in changed.items()) + "]" if changed else "")
    if program_tag:
        label = label[:-1] + f",program={program_tag}]" if label.endswith("]") else label + f"[program={program_tag}]"
    flat = _flat(config)
    if any(flat.get(k) == v for k, v in UPPER_BOUND_SETTINGS.items()):
        label += f" ({UPPER_BOUND})"
    return label
