"""A plan's facts on an instance page (a family offers them as a `FactTask`) as HTML."""

from __future__ import annotations

from html import escape

from csp.tasks.facts import FactChanges


def _facts(items: list[str]) -> str:
    return "<br>".join(escape(item) for item in items) if items else "-"


def fact_changes_html(changes: FactChanges) -> str:
    """The static and initial facts as two lists, then one left-aligned row per step: added, deleted."""
    rows = "".join(f"<tr><td>{escape(step.heading)}</td><td class=\"added\">{_facts(step.added)}</td>"
                   f"<td class=\"deleted\">{_facts(step.deleted)}</td>"
                   f"<td>{escape(step.note)}</td></tr>" for step in changes.steps)
    table = ("<table class=\"facts\"><thead><tr><th>step</th><th>added</th><th>deleted</th><th>note</th></tr>"
             f"</thead><tbody>{rows}</tbody></table>") if changes.steps else "<p>No plan steps to show.</p>"
    return (f"<p><b>Static facts</b> (no action changes them; {len(changes.static)}): "
            f"{escape(', '.join(changes.static)) or '-'}</p>"
            f"<p><b>Initial state</b> (the others; {len(changes.initial)}): "
            f"{escape(', '.join(changes.initial)) or '-'}</p>{table}")
