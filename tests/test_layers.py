"""The layering of csp's packages, read from the import statements of every module (no module is imported)."""

from __future__ import annotations

import ast
import functools
from pathlib import Path

import networkx as nx
import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = ("csp", "csp_toolkit")
# What the core (tasks and what they share) must never reach: the layers built on top of it.
UPPER = ("csp.run", "csp.methods", "csp.oracle", "csp.cli", "csp.report")


def _module_name(path: Path) -> str:
    """The dotted name of a source file (a package's __init__ is the package)."""
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _named_imports(path: Path) -> set[str]:
    """Every module an import statement of the file names, relative ones resolved; `from a import b` names a and a.b."""
    module = _module_name(path)
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            names.add(target)
            names.update(f"{target}.{alias.name}" for alias in node.names)  # b may be a submodule
    return names


@functools.cache
def imports() -> dict[str, frozenset[str]]:
    """Module -> the project's modules it imports, for every module but the thin `__main__` entry points."""
    files = [p for top in SOURCES for p in (ROOT / top).rglob("*.py") if "templates" not in p.parts]
    named = {_module_name(p): _named_imports(p) for p in files}
    known = set(named)

    def existing(name: str) -> str | None:
        """The longest prefix of `name` that is one of the project's modules (a.b.Class -> a.b)."""
        while name and name not in known:
            name = name.rpartition(".")[0]
        return name or None

    return {module: frozenset(m for name in names if (m := existing(name)) is not None and m != module)
            for module, names in named.items() if not module.endswith(".__main__")}


def _within(module: str, package: str) -> bool:
    return module == package or module.startswith(package + ".")


def _offending(importer: str, forbidden: tuple[str, ...], *, exempt: str | None = None) -> list[str]:
    """`a -> b` for every import from a module of `importer` (but not of `exempt`) into one of `forbidden`."""
    return sorted(f"{module} -> {target}" for module, targets in imports().items()
                  if _within(module, importer) and not (exempt and _within(module, exempt))
                  for target in targets if any(_within(target, f) for f in forbidden))


def test_the_scan_sees_the_tree():
    """The scan finds the modules and their imports (a broken scan would make every rule pass)."""
    graph = imports()
    assert "csp.run.evaluation" in graph and "csp.tasks.base" in graph
    assert "csp.tasks.base" in graph["csp.tasks.gridworld.task"]


# The user-error vocabulary (UsageError, the exit codes) imports nothing, so every layer may raise it.
SHARED_LEAVES = {
    "csp_toolkit": (),  # runs inside the sandbox, where csp is not
    "csp.geometry": ("csp.errors",),
    "csp.sandbox": ("csp.errors",),
}


def test_the_error_vocabulary_imports_nothing_of_the_project():
    assert imports()["csp.errors"] == frozenset()


@pytest.mark.parametrize("leaf", sorted(SHARED_LEAVES))
def test_leaf_packages_import_nothing_of_the_project_but_themselves(leaf):
    """Geometry and the sandbox serve every layer; csp_toolkit runs inside the sandbox, where csp is not."""
    outside = [line for line in _offending(leaf, SOURCES)
               if not _within(target := line.split(" -> ")[1], leaf) and target not in SHARED_LEAVES[leaf]]
    assert outside == []


@pytest.mark.parametrize(("importer", "forbidden"), [
    ("csp.tasks", UPPER),
    ("csp.motion", UPPER),
    ("csp.published", UPPER),
    ("csp.variants", UPPER),
    ("csp.oracle", ("csp.methods", "csp.run", "csp.cli", "csp.report")),
    ("csp.lm", ("csp.methods", "csp.run", "csp.optimize", "csp.cli", "csp.report")),
    ("csp.methods", ("csp.run", "csp.oracle", "csp.cli", "csp.report")),
    ("csp.run", ("csp.cli", "csp.report")),
    ("csp.report", ("csp.cli",)),
])
def test_a_layer_never_imports_the_layers_above_it(importer, forbidden):
    """Tasks know nothing of how they are run; the oracle and methods know nothing of each other or of the run."""
    assert _offending(importer, forbidden) == []


def test_only_entry_points_import_the_command_lines():
    """Command-line code is the top: only `__main__` modules (left out of the scan) and csp.cli itself use it."""
    assert _offending("csp", ("csp.cli",), exempt="csp.cli") == []


def _unit(module: str) -> str:
    """The package a module counts in for cycles: a task family (csp.tasks.<family>) or csp's top-level package or module."""
    parts = module.split(".")
    if parts[:2] == ["csp", "tasks"] and len(parts) >= 3 and (ROOT / "csp" / "tasks" / parts[2]).is_dir():
        return ".".join(parts[:3])
    return ".".join(parts[:2])


def test_no_import_cycle_between_packages():
    """Packages import one another in one direction only, so each can be read (and loaded) on its own."""
    graph = nx.DiGraph((_unit(a), _unit(b)) for a, targets in imports().items() for b in targets
                       if _unit(a) != _unit(b))
    cycles = [sorted(component) for component in nx.strongly_connected_components(graph) if len(component) > 1]
    assert cycles == []


def _family(module: str) -> str | None:
    """The task family (csp.tasks.<family>) a module belongs to, or None for a module of no family."""
    unit = _unit(module)
    return unit if unit.startswith("csp.tasks.") else None


# The places that still import a family from outside it, each with why; the rule below fails on any other
# and on an entry no longer needed, so this list only shrinks.
FAMILY_IMPORTS_ALLOWED: dict[tuple[str, str], str] = {
    ("csp.cli.tasks", "csp.tasks.pddl"): "`import-pddl` is the PDDL family's own command line",
    ("csp.methods.genplan", "csp.tasks.pddl"): "GenPlan writes its planner over the task's PDDL encoding",
    ("csp.methods.llm_pddl", "csp.tasks.pddl"): "LLM+P writes a PDDL problem and reads the planner's plan",
    ("csp.oracle.pddl_problem", "csp.tasks.pddl"): "the oracle's PDDL problem for LLM+P is the task's encoding",
    ("csp.recorded.judge", "csp.tasks.pddl"): "PlanBench's recorded plans are judged as PDDL plans",
    ("csp.recorded.planbench_import", "csp.tasks.pddl"): "PlanBench's problems are imported as a PDDL family",
    ("csp.recorded.reading", "csp.tasks.pddl"): "PlanBench's recorded answers are read as PDDL actions",
    ("csp.tasks.boxnet_v2", "csp.tasks.boxnet"): "BoxNet v2 is BoxNet's rules with its own grid",
    ("csp.tasks.boxnet_v2", "csp.tasks.gridworld"): "BoxNet v2 reads its grid and paper checker as Gridworld's",
}


def _family_imports() -> set[tuple[str, str]]:
    """(importer, family) for every import of a family from outside it (a family's importer by its family)."""
    found = set()
    for module, targets in imports().items():
        for target in targets:
            family = _family(target)
            if family is not None and not _within(module, family):
                found.add((_family(module) or module, family))
    return found


def test_no_module_outside_a_family_imports_it_but_the_listed_places():
    """A family is reached through the Task contract and the registry, never by importing its package."""
    found = _family_imports()
    assert sorted(found - set(FAMILY_IMPORTS_ALLOWED)) == []
    assert sorted(set(FAMILY_IMPORTS_ALLOWED) - found) == []  # a place that no longer imports it leaves the list
