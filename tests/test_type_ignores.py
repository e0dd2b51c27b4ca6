"""Every `type: ignore` in the tree names its error code and says why beside it: `# type: ignore[code]  # why`."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
IGNORE = re.compile(r"#\s*type:\s*ignore\b(?P<rest>.*)$")
EXPLAINED = re.compile(r"^\[[a-z0-9-]+(,\s*[a-z0-9-]+)*\]\s+#\s*\S")


def unexplained() -> list[str]:
    """`path:line` of every `type: ignore` without a code and a reason after it, in csp/, csp_toolkit/ and tests/."""
    found = []
    for top in ("csp", "csp_toolkit", "tests"):
        for path in sorted((ROOT / top).rglob("*.py")):
            for number, line in enumerate(path.read_text().splitlines(), 1):
                match = IGNORE.search(line)
                if match and not EXPLAINED.match(match["rest"].strip()):
                    found.append(f"{path.relative_to(ROOT)}:{number}")
    return found


def test_the_rule_tells_explained_from_bare():
    tag = "# type" + ": ignore"  # spelled apart, so this file's own lines are not comments the scan finds

    def bare(comment: str) -> bool:
        match = IGNORE.search(f"x = 1  {tag}{comment}")
        return bool(match) and not EXPLAINED.match(match["rest"].strip())

    assert not bare("[attr-defined]  # set by the decorator")
    assert not bare("[index,assignment]  # why")
    assert bare("")
    assert bare("[misc]")
    assert bare("  # no code")


def test_every_type_ignore_gives_its_code_and_reason():
    assert unexplained() == []
