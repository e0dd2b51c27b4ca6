"""`python -m csp.tasks new NAME`: the family it writes works at once and touches only its four places.

The scaffold runs in a private copy of the tree (csp/, conf/, the specs, the test set-up), imported
through PYTHONPATH, so nothing is ever written into the checkout.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from csp.cli import tasks as cli

REPO = Path(__file__).resolve().parents[2]
NAME = "water_jugs"
# The four places a family is: its package, its spec, its Hydra choice and its test.
PLACES = (f"csp/tasks/{NAME}/", f"tasks/{NAME}.yaml", f"conf/task/{NAME}.yaml", f"tests/tasks/test_{NAME}.py")


def files(root: Path) -> set[str]:
    """Every file under `root`, relative, without Python's byte-code caches."""
    return {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file() and "__pycache__" not in p.parts}


@pytest.fixture(scope="module")
def tree(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A copy of what a run needs: the package, the configs, every spec and the test set-up."""
    root = tmp_path_factory.mktemp("tree")
    ignore = shutil.ignore_patterns("__pycache__")
    shutil.copytree(REPO / "csp", root / "csp", ignore=ignore)
    shutil.copytree(REPO / "conf", root / "conf")
    (root / "tasks").mkdir()
    for spec in (REPO / "tasks").glob("*.yaml"):
        shutil.copy(spec, root / "tasks")
    (root / "tests" / "tasks").mkdir(parents=True)
    shutil.copy(REPO / "tests" / "conftest.py", root / "tests")
    shutil.copy(REPO / "tests" / "tasks" / "test_contract.py", root / "tests" / "tasks")
    shutil.copy(REPO / "pyproject.toml", root)
    return root


def run(root: Path, *argv: str) -> subprocess.CompletedProcess[str]:
    """`python *argv` in the copy, importing the copy's csp ahead of the installed checkout."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("CSP_")}
    env["PYTHONPATH"] = str(root)
    return subprocess.run([sys.executable, *argv], cwd=root, env=env, capture_output=True, text=True, timeout=300)


def test_a_new_family_generates_runs_with_the_oracle_and_passes_its_tests(tree: Path, tmp_path: Path) -> None:
    before = files(tree)
    made = run(tree, "-m", "csp.tasks", "new", NAME, "--title", "Water Jugs")
    assert made.returncode == 0, made.stderr
    written = files(tree) - before
    assert files(tree) >= before  # nothing removed
    assert written == {f"csp/tasks/{NAME}/{f}" for f in ("__init__.py", "task.py", "rules.py", "solver.py",
                                                          "mutations.py", "drawing.py", "README.md")} | set(PLACES[1:])
    assert all(path.startswith(PLACES) for path in written)

    generated = run(tree, "-m", "csp.tasks", "generate", NAME)
    assert generated.returncode == 0, generated.stderr
    frozen = files(tree) - before - written
    assert frozen and all(path.startswith(f"tasks/{NAME}/instances/t") for path in frozen)
    assert "40 proven optimal" in generated.stdout

    out = tmp_path / "run"
    evaluated = run(tree, "-m", "csp", f"+task={NAME}", "model=oracle", "n=2", f"hydra.run.dir={out}")
    assert evaluated.returncode == 0, evaluated.stderr[-2000:]
    records = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert sorted(r["instance_id"] for r in records) == ["t1_00", "t1_01"]
    assert all(r["success_strict"] for r in records)

    # The family's own tests, and the contract test, which finds the family through the registry (no list to extend).
    tested = run(tree, "-m", "pytest", "-v", "-p", "no:cacheprovider", f"tests/tasks/test_{NAME}.py",
                 "tests/tasks/test_contract.py", "-k", NAME)
    assert tested.returncode == 0, tested.stdout[-2000:]
    passed = [line for line in tested.stdout.splitlines() if " PASSED" in line]
    assert any(line.startswith(f"tests/tasks/test_{NAME}.py::") for line in passed), tested.stdout[-2000:]
    assert any(line.startswith("tests/tasks/test_contract.py::") and f"[{NAME}]" in line for line in passed)
    assert files(tree) - before - written - frozen == set()  # running and testing wrote nothing in the tree


@pytest.mark.parametrize(("name", "says"), [
    ("9lives", "not a lower-case Python identifier"),
    ("water-jugs", "not a lower-case Python identifier"),
    ("WaterJugs", "not a lower-case Python identifier"),
    ("class", "not a lower-case Python identifier"),
    ("gridworld", "already exists"),
    ("pddl_ferry", "already exists"),
    ("base", "already exists"),
])
def test_a_bad_or_taken_name_is_refused_in_one_line(name: str, says: str, capsys: pytest.CaptureFixture[str]) -> None:
    before = files(REPO / "csp" / "tasks"), files(REPO / "conf"), files(REPO / "tests" / "tasks")
    assert cli.main(["new", name]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: ") and says in err
    assert (files(REPO / "csp" / "tasks"), files(REPO / "conf"), files(REPO / "tests" / "tasks")) == before


def test_a_title_that_would_break_the_files_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["new", "fresh_family_name", "--title", 'Jugs "deluxe"']) == 2
    assert "title" in capsys.readouterr().err
    assert not (REPO / "csp" / "tasks" / "fresh_family_name").exists()
