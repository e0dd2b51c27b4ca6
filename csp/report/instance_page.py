"""One HTML page per instance result: prompt, each round's steps, the final verdict, the drawn plan."""

from __future__ import annotations

import logging
import os
from html import escape
from pathlib import Path

from csp.report.aggregate import Entry
from csp.report.htmlbase import page, pre, verdict_badge
from csp.report.plots import slug
from csp.report.steps import fault_html, fault_title, rounds_html
from csp.run.transcript import InstanceTranscript, LMCall

log = logging.getLogger(__name__)


def page_path(entry: Entry) -> Path:
    """The page's path relative to the report folder."""
    r = entry.record
    return Path("instances") / slug(r.task) / slug(r.method) / slug(r.model) / slug(entry.run.name) / \
        f"{slug(r.instance_id)}.html"


def render_plan(entry: Entry, answer: str | None, out_png: Path) -> str:
    """The drawn plan of a motion task as an <img> (relative), or a note saying why there is none."""
    from csp.report.render import UnreadableAnswer, render
    from csp.tasks.store import find_instance

    r = entry.record
    note = ""
    try:
        instance = find_instance(r.task, r.instance_id, r.split)
        try:
            render(r.task, instance, answer, out_png)
        except UnreadableAnswer as exc:  # no plan to draw: the instance alone, saying why
            render(r.task, instance, None, out_png)
            note = f"<p class=\"note\">No plan drawn: {escape(str(exc))}; the instance alone:</p>"
    except Exception as exc:  # a missing instance or a drawing fault must not stop the report
        log.warning("no drawing for %s/%s: %s", r.task, r.instance_id, exc)
        return f"<p class=\"note\">The plan could not be drawn: {escape(str(exc).splitlines()[0] if str(exc) else '')}</p>"
    return f"{note}<img class=\"plot\" alt=\"rendered plan\" src=\"{escape(out_png.name)}\">"


def _fact_states(entry: Entry, answer: str | None) -> str:
    """The plan as its facts, when the task offers them (`FactTask`): static ones once, then each step's changes."""
    from csp.report.facts import fact_changes_html
    from csp.tasks.base import FactTask, get_task
    from csp.tasks.store import find_instance

    r = entry.record
    task = get_task(r.task)
    if not isinstance(task, FactTask):  # the family offers no facts: no instance to read
        return ""
    try:
        facts = task.plan_facts(find_instance(r.task, r.instance_id, r.split), answer)
    except Exception as exc:  # a missing instance must not stop the report
        log.warning("no fact list for %s/%s: %s", r.task, r.instance_id, exc)
        return ""
    return fact_changes_html(facts) if facts is not None else ""


def instance_html(entry: Entry, transcript: InstanceTranscript | None, *, plan_img: str, index_href: str) -> str:
    r = entry.record
    oracle = " <span class=\"badge oracle\">oracle: reference solver, not an LLM</span>" if entry.is_oracle else ""
    title = f"{r.task} · {entry.method} · {entry.model} · {r.instance_id}"
    ratio = f"{r.ratio:.3f}" if r.ratio is not None else "-"
    body = [f"<p><a href=\"{escape(index_href)}\">back to the report</a></p>", f"<h1>{escape(title)}{oracle}</h1>",
            "<section id=\"verdict\"><h2>Final verdict</h2><table>",
            f"<tr><td>strict</td><td class=\"verdict-strict\">{verdict_badge(r.strict)} "
            f"{escape(r.strict.message)}</td></tr>",
            f"<tr><td>paper</td><td class=\"verdict-paper\">{verdict_badge(r.paper)} {escape(r.paper.message)}</td></tr>",
            f"<tr><td>optimality ratio</td><td>{ratio}</td></tr>",
            f"<tr><td>rounds / stop</td><td>{r.rounds} / {escape(r.stop_reason)}</td></tr>",
            f"<tr><td>LM calls, tokens in/out, cost</td><td>{r.lm_calls}, {r.tokens_in}/{r.tokens_out}, "
            f"${r.cost_usd:.4f}</td></tr>",
            *([f"<tr><td>cached calls (DSPy's cache, $0 spent), tokens in/out, first cost</td><td>{r.cached_calls}, "
               f"{r.cached_tokens_in}/{r.cached_tokens_out}, ${r.cached_cost_usd:.4f}</td></tr>"]
              if r.cached_calls else []),
            f"<tr><td>tier, split, run</td><td>{r.tier}, {escape(r.split)}, {escape(str(entry.run.path))}</td></tr>",
            *([f"<tr><td>source file</td><td class=\"source\">{escape(r.source)}</td></tr>"] if r.source else []),
            "<tr><td>roles</td><td>" + escape("; ".join(f"{role}: {m.tag} ({m.name})" for role, m in r.roles.items()))
            + "</td></tr>",
            *([f"<tr><td>program</td><td>{escape(r.program.describe())}</td></tr>"] if r.program else [])]
    if r.fault is not None:
        body.append(f"<tr><td>fault</td><td class=\"fault-class\">{escape(fault_title(r.fault))}</td></tr>")
    elif r.error:  # an older result: its error was recorded without a class
        body.append(f"<tr><td>error (unclassified)</td><td>{escape(r.error)}</td></tr>")
    body.append("</table></section>")
    fault = r.fault or (transcript.fault if transcript is not None else None)
    if fault is not None:
        body += ["<section id=\"fault\"><h2>Fault</h2>", fault_html(fault), "</section>"]
    if transcript is None:
        body.append("<p>No transcript was found for this instance.</p>")
    else:
        body += ["<h2>Prompt</h2>", pre(transcript.prompt, "prompt"), "<h2>Final answer</h2>",
                 pre(transcript.answer or "(none)", "answer")]
        if plan_img:
            body += ["<h2>Rendered plan</h2>", plan_img]
        body += ["<h2>Rounds</h2>", rounds_html(transcript.trace), "<h2>LM calls</h2>", calls_html(transcript.calls)]
    return page(title, "\n".join(body))


FINISH_NOTES = {"length": "length (cut at the output limit)", "content_filter": "content_filter (refused)"}


def _usage(call: LMCall) -> tuple[int, int]:
    """Prompt and completion tokens of a call (a cached call: those of the original reply)."""
    if call.cached and call.cached_usage is not None:
        return call.cached_usage.prompt_tokens, call.cached_usage.completion_tokens
    usage = call.usage if isinstance(call.usage, dict) else {}
    try:
        return int(usage.get("prompt_tokens") or 0), int(usage.get("completion_tokens") or 0)
    except (TypeError, ValueError):
        return 0, 0


def calls_html(calls: list[LMCall]) -> str:
    """Every LM call of the instance: its role, model, why its reply stopped, output limit, tokens and cost."""
    if not calls:
        return "<p>No LM calls were recorded.</p>"
    rows = []
    for i, call in enumerate(calls, start=1):
        tokens_in, tokens_out = _usage(call)
        finish = FINISH_NOTES.get(call.finish_reason or "", call.finish_reason or "-")
        css = " class=\"truncated\"" if call.finish_reason == "length" else ""
        rows.append(f"<tr{css}><td>{i}</td><td>{escape(call.role)}</td>"
                    f"<td>{escape(call.response_model or call.model or '-')}</td>"
                    f"<td class=\"finish-reason\">{escape(finish)}</td>"
                    f"<td>{call.max_tokens if call.max_tokens is not None else '-'}</td>"
                    f"<td>{tokens_in}/{tokens_out}</td><td>${call.cost:.4f}</td>"
                    f"<td>{'yes' if call.cached else 'no'}</td></tr>")
    return ("<table class=\"calls\"><thead><tr><th>call</th><th>role</th><th>model</th><th>finish reason</th>"
            "<th>max tokens</th><th>tokens in/out</th><th>cost</th><th>cached</th></tr></thead><tbody>"
            + "".join(rows) + "</tbody></table>")


def _is_motion(task_name: str) -> bool:
    """Whether the task's plans are motions to draw (a task no longer registered has none)."""
    from csp.tasks.base import UnknownTask, get_task

    try:
        return get_task(task_name).motion
    except UnknownTask:
        return False


def write_instance_page(entry: Entry, out: Path, *, draw_plans: bool) -> Path:
    """Write the page (and its drawing, for motion tasks) under `out`; returns its relative path."""
    rel = page_path(entry)
    target = out / rel
    target.parent.mkdir(parents=True, exist_ok=True)
    transcript = entry.run.transcript(entry.record.instance_id)
    plan_img = ""
    if draw_plans and _is_motion(entry.record.task) and transcript is not None:
        plan_img = render_plan(entry, transcript.answer, target.with_suffix(".png"))
    elif transcript is not None:
        plan_img = _fact_states(entry, transcript.answer)
    index_href = os.path.relpath(out / "report.html", target.parent)
    target.write_text(instance_html(entry, transcript, plan_img=plan_img, index_href=index_href))
    return rel
