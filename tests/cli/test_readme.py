"""The README stays true to the code: its layout names every folder of the tree, and its method example runs."""

from __future__ import annotations

import re
import types
from pathlib import Path

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.dummies import DummyLM

from csp.methods import registry
from csp.tasks.base import get_task, task_names
from csp.tasks.store import load_instances

REPO = Path(__file__).resolve().parents[2]
README = (REPO / "README.md").read_text()


def section(title: str) -> str:
    """The text of the README section `## title`, up to the next section."""
    start = README.index(f"\n## {title}\n")
    end = README.find("\n## ", start + 1)
    return README[start:end if end != -1 else None]


def layout_paths() -> list[str]:
    """The paths the Layout section lists, one per line, as written (`csp/tasks/<family>/` included)."""
    block = re.search(r"```\n(.*?)```", section("Layout"), re.DOTALL)
    assert block is not None
    return [line.split()[0] for line in block.group(1).splitlines() if line and not line.startswith(" ")]


def test_the_layout_names_every_folder_of_the_package() -> None:
    listed = set(layout_paths())
    families = set(task_names())
    folders = sorted(p.relative_to(REPO).as_posix() for top in ("csp", "csp_toolkit") for p in [REPO / top,
                     *(REPO / top).rglob("*")] if p.is_dir() and "__pycache__" not in p.parts)
    missing = [f for f in folders if f"{f}/" not in listed
               and not (f.count("/") == 2 and f.startswith("csp/tasks/") and f.rsplit("/", 1)[1] in families)
               and f != "csp/cli/templates"]  # listed through its one folder, templates/task/
    assert missing == []
    gone = [p for p in listed if "<" not in p and p.startswith("csp") and not (REPO / p.rstrip("/")).exists()]
    assert gone == []


def test_the_add_a_method_example_runs_as_printed(monkeypatch: pytest.MonkeyPatch) -> None:
    code = re.search(r"```python\n(.*?)```", section("Add a method"), re.DOTALL)
    assert code is not None
    monkeypatch.setattr(registry, "_REGISTRY", dict(registry._REGISTRY))  # the example registers into a copy
    module = types.ModuleType("readme_method")
    exec(compile(code.group(1), "README.md", "exec"), module.__dict__)  # the README's own example, as printed
    assert registry.method_class("hinted") is module.Hinted
    task, instance = get_task("gridworld"), load_instances("gridworld")[0]
    assert instance.reference is not None
    lm = DummyLM([{"answer": f"<<<{instance.reference.answer}>>>"}])
    with dspy.context(lm=lm, adapter=ChatAdapter()):
        result = module.Hinted(task, hint="Mind the obstacles.")(question=task.prompt(instance))
    assert "Mind the obstacles." in str(lm.history[0]["messages"]) and task.check(instance, result.answer).valid
