"""The core works without the optional extras: inspect_ai is imported only by the bridge, pyarrow only when a
parquet file is written."""

from __future__ import annotations

import ast
import functools
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2] / "csp"


@functools.cache
def _imports() -> dict[str, list[tuple[str, bool]]]:
    """Every absolute import of each source file naming an extra, with whether it is at the module's top level."""
    out = {}
    for path in ROOT.rglob("*.py"):
        text = path.read_text()
        if "inspect_ai" not in text and "pyarrow" not in text:
            continue  # parsing only the files that name either keeps this fast
        tree = ast.parse(text)
        top = set(map(id, tree.body))
        out[str(path.relative_to(ROOT))] = [
            (name, id(node) in top) for node in ast.walk(tree)
            for name in ([a.name for a in node.names] if isinstance(node, ast.Import)
                         else [node.module or ""] if isinstance(node, ast.ImportFrom) and not node.level else [])]
    return out


def _importers(module: str) -> dict[str, bool]:
    """Each source file importing `module`, and whether any of those imports is at the top level."""
    found: dict[str, bool] = {}
    for path, names in _imports().items():
        for name, at_top in names:
            if name == module or name.startswith(module + "."):
                found[path] = found.get(path, False) or at_top
    return found


def test_only_the_bridge_imports_inspect_ai():
    importers = _importers("inspect_ai")
    assert importers and all(path.startswith("integrations/inspect_ai/") for path in importers)


def test_pyarrow_is_imported_only_when_writing_parquet():
    assert _importers("pyarrow") == {"tasks/export.py": False}
