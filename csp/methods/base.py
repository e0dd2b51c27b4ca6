"""What every method shares: code extraction, the answer's choice, the role binding and the method's label."""

from __future__ import annotations

import functools
import re
from collections.abc import Set as AbstractSet
from typing import TYPE_CHECKING, Any

from csp.methods.result import AnswerSource
from csp.provenance import CONF_DIR, Role
from csp.tasks.base import ParseError, Task

if TYPE_CHECKING:  # csp.methods stays light to import: task modules (and sandboxed programs) read its result types
    import dspy

_PY_FENCE = re.compile(r"```(?:python|py|Python)?[ \t]*\n(.*?)```", re.DOTALL)


def extract_code(text: str | None) -> str | None:
    """The longest fenced Python block in `text`, or the text itself when it parses as a program."""
    if not text:
        return None
    blocks = [b for b in _PY_FENCE.findall(text) if b.strip()]
    if blocks:
        return max(blocks, key=len)
    import ast

    try:
        tree = ast.parse(text)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return None
    # A bare expression such as a sentence that happens to parse is not a program.
    return text if any(not isinstance(node, ast.Expr) for node in tree.body) else None


def answer_from(task: Task, program_output: str | None, response_text: str) -> tuple[str, AnswerSource]:
    """One final answer: the program's output if it parses as an answer, else the response text."""
    if program_output and not isinstance(parse_safely(task, program_output), ParseError):
        return program_output, "program_output"
    return response_text, "response_text"


def parse_safely(task: Task, text: str) -> Any:
    """`task.parse`, with any crash of the parser on hostile text (deep nesting, huge output) a ParseError.

    Whatever a program prints must become a verdict, never an exception that loses the run's trace."""
    try:
        return task.parse(text)
    except Exception as exc:  # RecursionError, MemoryError, a parser bug: the text is not an answer
        return ParseError(code="unparseable", message=f"the answer text broke the parser: {type(exc).__name__}")


def short(text: str | None, limit: int = 1500) -> str:
    """A text clipped for prompts, marking what was cut."""
    if not text:
        return ""
    return text if len(text) <= limit else text[: limit // 2] + "\n...[clipped]...\n" + text[-limit // 2 :]


# -- which model serves each predictor ---------------------------------------------------------------
def role_of(program: dspy.Module, predictor_name: str) -> Role:
    """The model role (task, check, steer) the method declares for one of its predictors (`ROLES` on its class).

    A key names a predictor or a module holding predictors (`agent` covers `agent.react`)."""
    roles: dict[str, Role] = getattr(type(program), "ROLES", {})
    for prefix, role in roles.items():
        if predictor_name == prefix or predictor_name.startswith(prefix + "."):
            return role
    raise ValueError(f"{type(program).__name__} declares no role for its predictor {predictor_name!r} (ROLES)")


# -- the method's label ------------------------------------------------------------------------------
# Config keys that describe the run, not the method's behaviour nor its constructor: the config's name,
# the implementation it selects, the loaded program (labelled by its own tag) and the permission to load
# an oracle-compiled program.
RUN_KEYS = frozenset({"name", "kind", "program", "allow_oracle_program"})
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


def _method_yaml(name: str) -> dict[str, Any]:
    """A conf/method entry with its defaults list applied ({} when there is none)."""
    import copy

    return copy.deepcopy(_method_yaml_cached(name))


@functools.cache
def _method_yaml_cached(name: str) -> dict[str, Any]:
    import yaml

    path = CONF_DIR / "method" / f"{name}.yaml"
    if not path.is_file():
        return {}
    data = yaml.safe_load(path.read_text()) or {}
    merged: dict[str, Any] = {}
    for parent in data.pop("defaults", None) or []:
        if isinstance(parent, str) and parent != "_self_":
            merged.update(_method_yaml(parent))
    merged.update(data)
    return merged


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
    defaults.update(_method_yaml(kind))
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
    for path in sorted((CONF_DIR / "method").glob("*.yaml")):
        data = _method_yaml(path.stem)
        if str(data.get("kind") or data.get("name")) == kind:
            variants[str(data.get("name", path.stem))] = changed_settings(data)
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
