"""`python -m csp.tasks new NAME`: a new task family, written from the water-jug template, that works at once.

A family is four places: its package `csp/tasks/NAME/`, its spec `tasks/NAME.yaml`, its Hydra choice
`conf/task/NAME.yaml` and its test `tests/tasks/test_NAME.py`. Everything else (the registry, the
report, the oracle, the contract test) finds it through the registry.
"""

from __future__ import annotations

import importlib.util
import keyword
import string
import subprocess
import sys
from pathlib import Path

from pydantic import BaseModel

import csp
from csp.errors import UsageError
from csp.tasks import store
from csp.tasks.base import all_task_names

TEMPLATES = Path(__file__).with_name("templates") / "task"
_TITLE_REFUSED = set('"\\`$\n\r')  # the title is written into docstrings, Markdown and YAML as it is


class Family(BaseModel):
    """A new family's names: the task name, its class name and its display title."""

    name: str
    class_name: str
    title: str


class Created(BaseModel):
    """What `new` wrote: the family and its files, in the order written."""

    family: Family
    files: list[Path]


def project_root() -> Path:
    """The checkout holding `csp/`, `conf/` and `tests/` (the one this package is imported from)."""
    return Path(csp.__file__).resolve().parents[1]


def family_of(name: str, title: str | None = None) -> Family:
    """The family's names, refusing a task name that is not a lower-case identifier or a bad title."""
    if not (name.isidentifier() and name == name.lower() and not name.startswith("_") and not keyword.iskeyword(name)):
        raise UsageError(f"task name {name!r} is not a lower-case Python identifier (e.g. water_jugs)")
    title = name.replace("_", " ").title() if title is None else title.strip()
    if not title or _TITLE_REFUSED & set(title):
        raise UsageError(f"title {title!r} must be one non-empty line without quotes, backslashes, backticks or $")
    return Family(name=name, class_name="".join(part.capitalize() for part in name.split("_")), title=title)


def destinations(name: str, root: Path, conf_dir: Path) -> dict[str, Path]:
    """Template file name -> where it is written for the family `name`."""
    package = root / "csp" / "tasks" / name
    return {
        "__init__.py.tmpl": package / "__init__.py",
        "task.py.tmpl": package / "task.py",
        "rules.py.tmpl": package / "rules.py",
        "solver.py.tmpl": package / "solver.py",
        "mutations.py.tmpl": package / "mutations.py",
        "drawing.py.tmpl": package / "drawing.py",
        "README.md.tmpl": package / "README.md",
        "spec.yaml.tmpl": store.spec_path(name),
        "conf.yaml.tmpl": conf_dir / "task" / f"{name}.yaml",
        "test.py.tmpl": root / "tests" / "tasks" / f"test_{name}.py",
    }


def scaffold(name: str, title: str | None = None, root: Path | None = None, conf_dir: Path | None = None) -> Created:
    """Write the family `name` from the template; refuses a name already taken, writing nothing."""
    from csp.conf import CONF_DIR

    family = family_of(name, title)
    root = root or project_root()
    targets = destinations(name, root, conf_dir or CONF_DIR)
    taken = [path for path in (*targets.values(), store.instances_dir(name).parent, root / "csp" / "tasks" / f"{name}.py")
             if path.exists()]
    if name in all_task_names() or taken:
        where = f" ({taken[0]} exists)" if taken else ""
        raise UsageError(f"task {name!r} already exists{where}; choose another name")
    values = {"name": family.name, "Class": family.class_name, "title": family.title}
    # Every file is rendered before any is written, so a broken template leaves nothing behind.
    texts = {path: string.Template((TEMPLATES / template).read_text()).substitute(values)
             for template, path in targets.items()}
    for path, text in texts.items():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    sort_imports([path for path in texts if path.suffix == ".py"], root)
    return Created(family=family, files=list(targets.values()))


def sort_imports(files: list[Path], root: Path) -> None:
    """Sort the new modules' imports with ruff, under the project's settings: where the family's own
    imports go among `csp.tasks.*` depends on its name. Without ruff (no dev extra) they stay as written."""
    if importlib.util.find_spec("ruff") is None:
        return
    subprocess.run([sys.executable, "-m", "ruff", "check", "--select", "I", "--fix", "--quiet", "--no-cache", *map(str, files)],
                   cwd=root, check=False, capture_output=True)
