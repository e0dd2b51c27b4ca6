"""One HTML page per instance result: prompt, each round's steps, the final verdict, the drawn plan."""

from __future__ import annotations

import json
import logging
import os
from html import escape
from pathlib import Path
from typing import Any

from csp.report.aggregate import Entry
from csp.report.htmlbase import page, pre, verdict_badge
from csp.report.plots import slug

log = logging.getLogger(__name__)


def page_path(entry: Entry) -> Path:
    """The page's path relative to the report folder."""
    r = entry.record
    return Path("instances") / slug(r.task) / slug(r.method) / slug(r.model) / slug(entry.run.name) / \
        f"{slug(r.instance_id)}.html"


def _execution(data: dict[str, Any] | None) -> str:
    if not data:
        return "<p>No program was run.</p>"
    status = "timed out" if data.get("timed_out") else data.get("killed_reason") or f"exit code {data.get('exit_code')}"
    parts = [f"<p>Execution: {escape(str(status))}, {float(data.get('wall_s') or 0):.2f} s</p>",
             "<h5>stdout</h5>", pre(data.get("stdout") or "(no output)", "stdout")]
    if (data.get("stderr") or "").strip():
        parts += ["<h5>stderr</h5>", pre(data.get("stderr"), "stderr")]
    return "".join(parts)


def _step(step: dict[str, Any]) -> str:
    kind = str(step.get("kind", "?"))
    data = step.get("data") or {}
    if kind == "task_llm":
        parts = ["<h4>TaskLLM: program</h4>"]
        if data.get("guidance"):
            parts += ["<h5>guidance received</h5>", pre(data["guidance"])]
        if data.get("reasoning"):
            parts += ["<h5>reasoning</h5>", pre(data["reasoning"])]
        parts += ["<h5>program</h5>", pre(data.get("program") or "(no code)", "program"), _execution(data.get("execution")),
                  f"<p>Answer taken from: {escape(str(data.get('answer_source', '?')))}</p>"]
        return "".join(parts)
    if kind == "check_llm":
        parts = [f"<h4>CheckLLM: attempt {int(data.get('attempt', 0)) + 1}</h4>"]
        if data.get("failure"):
            parts.append(f"<p>Failed: {escape(str(data['failure']))}</p>")
        parts += ["<h5>checking program</h5>", pre(data.get("program") or "(no code)")]
        if data.get("execution"):
            parts += ["<h5>checker verdict (program output)</h5>", _execution(data["execution"])]
        return "".join(parts)
    if kind == "complexity":
        return (f"<h4>Symbolic complexity checker</h4><p>score {escape(str(data.get('score', '-')))} "
                f"(threshold {escape(str(data.get('threshold', '-')))}; scorer {escape(str(data.get('scorer', '-')))})"
                f"</p>{pre(data.get('summary') or '(no summary)')}")
    if kind == "steer_llm":
        return (f"<h4>SteerLLM: decision <span class=\"decision\">{escape(str(data.get('decision', '?')))}</span></h4>"
                + (pre(data["guidance"]) if data.get("guidance") else ""))
    return _generic_step(kind, data)


def _generic_step(kind: str, data: dict[str, Any]) -> str:
    """Any other method's step: its program and execution laid out as CSP's are, the rest as JSON."""
    parts = [f"<h4>{escape(kind.replace('_', ' '))}</h4>"]
    rest = dict(data)
    for key in ("reasoning", "thought"):
        if rest.get(key):
            parts += [f"<h5>{key}</h5>", pre(str(rest.pop(key)))]
    program = rest.pop("program", None)
    args = rest.get("args")
    if not program and isinstance(args, dict) and args.get("code"):
        program = rest.pop("args")["code"]  # a code-interpreter tool call
    if program:
        parts += ["<h5>program</h5>", pre(str(program), "program")]
    if isinstance(rest.get("execution"), dict):
        parts.append(_execution(rest.pop("execution")))
    if rest.get("observation"):
        parts += ["<h5>tool output</h5>", pre(str(rest.pop("observation")))]
    if rest:
        parts.append(pre(json.dumps(rest, indent=1, default=str)))
    return "".join(parts)


def _rounds(trace: list[dict[str, Any]]) -> str:
    if not trace:
        return "<p>No trace was recorded.</p>"
    by_round: dict[int, list[dict[str, Any]]] = {}
    for step in trace:
        by_round.setdefault(int(step.get("round", 0)), []).append(step)
    return "".join(f"<section class=\"round\"><h3>Round {rnd + 1}</h3>{''.join(_step(s) for s in steps)}</section>"
                   for rnd, steps in sorted(by_round.items()))


def render_plan(entry: Entry, answer: str | None, out_png: Path) -> str:
    """The drawn plan of a motion task as an <img> (relative), or a note saying why there is none."""
    from csp.report.render import render
    from csp.tasks.store import find_instance

    r = entry.record
    try:
        instance = find_instance(r.task, r.instance_id, r.split)
        render(r.task, instance, answer, out_png)
    except Exception as exc:  # a missing instance or a drawing fault must not stop the report
        log.warning("no drawing for %s/%s: %s", r.task, r.instance_id, exc)
        return f"<p class=\"note\">The plan could not be drawn: {escape(str(exc).splitlines()[0] if str(exc) else '')}</p>"
    return f"<img class=\"plot\" alt=\"rendered plan\" src=\"{escape(out_png.name)}\">"


def _fact_states(entry: Entry, answer: str | None) -> str:
    """A PDDL family's plan as the true facts per step (csp.tasks.pddl.drawing); other tasks: none."""
    from csp.tasks.base import get_task
    from csp.tasks.store import find_instance

    r = entry.record
    try:
        task = get_task(r.task)
        if not hasattr(task, "states_of"):
            return ""
        from csp.tasks.pddl.drawing import facts_html

        return facts_html(task, find_instance(r.task, r.instance_id, r.split), answer)  # type: ignore[arg-type]
    except Exception as exc:  # a missing instance must not stop the report
        log.warning("no fact list for %s/%s: %s", r.task, r.instance_id, exc)
        return ""


def instance_html(entry: Entry, transcript: dict[str, Any] | None, *, plan_img: str, index_href: str) -> str:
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
            "<tr><td>roles</td><td>" + escape("; ".join(f"{role}: {m.tag} ({m.name})" for role, m in r.roles.items()))
            + "</td></tr>",
            *([f"<tr><td>program</td><td>{escape(r.program.describe())}</td></tr>"] if r.program else [])]
    if r.error:
        body.append(f"<tr><td>LM fault</td><td>{escape(r.error)}</td></tr>")
    body.append("</table></section>")
    if transcript is None:
        body.append("<p>No transcript was found for this instance.</p>")
    else:
        body += ["<h2>Prompt</h2>", pre(transcript.get("prompt"), "prompt"), "<h2>Final answer</h2>",
                 pre(transcript.get("answer") or "(none)", "answer")]
        if plan_img:
            body += ["<h2>Rendered plan</h2>", plan_img]
        body += ["<h2>Rounds</h2>", _rounds(transcript.get("trace") or [])]
    return page(title, "\n".join(body))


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
        plan_img = render_plan(entry, transcript.get("answer"), target.with_suffix(".png"))
    elif transcript is not None:
        plan_img = _fact_states(entry, transcript.get("answer"))
    index_href = os.path.relpath(out / "report.html", target.parent)
    target.write_text(instance_html(entry, transcript, plan_img=plan_img, index_href=index_href))
    return rel
