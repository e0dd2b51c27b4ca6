"""The house's sizes: no module over 600 lines, no family's task.py over 400, no function over 80, unless the
code says why in a `# size: <reason>` line (the module's, or the function's, just above its def)."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SOURCES = [p for top in ("csp", "csp_toolkit") for p in sorted((ROOT / top).rglob("*.py"))]
MODULE_LINES, TASK_MODULE_LINES, FUNCTION_LINES = 600, 400, 80
REASON = "# size:"


def _has_reason(lines: list[str]) -> bool:
    return any(line.strip().startswith(REASON) and line.strip() != REASON for line in lines)


def _oversized_modules() -> list[str]:
    found = []
    for path in SOURCES:
        lines = path.read_text().splitlines()
        limit = TASK_MODULE_LINES if path.name == "task.py" and path.parent.parent.name == "tasks" else MODULE_LINES
        if len(lines) > limit and not _has_reason(lines):
            found.append(f"{path.relative_to(ROOT)}: {len(lines)} lines (at most {limit})")
    return found


def _oversized_functions() -> list[str]:
    found = []
    for path in SOURCES:
        text = path.read_text()
        lines = text.splitlines()
        for node in ast.walk(ast.parse(text, str(path))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                first = min([node.lineno, *(d.lineno for d in node.decorator_list)])
                length = (node.end_lineno or node.lineno) - node.lineno + 1
                if length > FUNCTION_LINES and not _has_reason(lines[max(0, first - 3):first - 1]):
                    found.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}: {length} lines")
    return found


def test_no_module_is_over_its_size_without_saying_why():
    assert _oversized_modules() == []


def test_no_function_is_over_80_lines_without_saying_why():
    assert _oversized_functions() == []


def test_a_reason_must_say_something():
    assert _has_reason(["# size: one table of the paper's 70 figures, read top to bottom"])
    assert not _has_reason(["# size:"]) and not _has_reason(["# a comment"])
