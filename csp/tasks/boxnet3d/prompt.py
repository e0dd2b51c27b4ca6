"""BoxNet3D's question and answer: the prompt (the scene described, the rules, the answer format), reading
a problem back from a prompt's text (for oracles and re-planning), and reading an answer into actions."""

from __future__ import annotations

import re
from typing import Any

from csp.tasks.base import ParseError
from csp.tasks.boxnet3d.models import DONE, OFF, Boxnet3dInstance, Boxnet3dPlan, PickPlace
from csp.tasks.boxnet3d.rules import RegionProblem, problem_of
from csp.tasks.parsing import DuplicateKey, canonical_text, extract_answer, first_json_value


def prompt_text(instance: Boxnet3dInstance) -> str:
    """The prompt: the setting, the scene, the rules and the answer format."""
    return f"{PROMPT_HEAD}\n\n{describe_scene(instance)}\n\n{PROMPT_RULES}"


def describe_scene(instance: Boxnet3dInstance) -> str:
    """The state text: arms and their reach, bowls, and where every box lies."""
    p = problem_of(instance)
    lines = ["Arms and the zones each can reach:"]
    lines += [f"- {a} reaches: {', '.join(s.reach)}" for a, s in instance.arms.items()]
    lines.append(f"Each border zone holds at most {instance.border_capacity} boxes at a time.")
    lines.append("Bowls:")
    for b, bowl in instance.bowls.items():
        lines.append(f"- {b} ({bowl.color}) in {p.bowl_zone[b]} at ({bowl.center[0]:.3f}, {bowl.center[1]:.3f})")
    lines.append("Boxes:")
    for b, box in instance.boxes.items():
        zone = p.start[b]
        where = f"in {p.bowl_of(b)} (done)" if zone == DONE else ("outside every zone" if zone == OFF else f"in {zone}")
        lines.append(f"- {b} ({box.color}) {where} at ({box.position[0]:.3f}, {box.position[1]:.3f})")
    return "\n".join(lines)


_ARM_LINE = re.compile(r"^- (\S+) reaches: (.+)$", re.M)
_CAP_LINE = re.compile(r"holds at most (\d+) boxes")
_BOWL_LINE = re.compile(r"^- (bowl_\S+) \((\w+)\) in (\S+) at", re.M)
_BOX_LINE = re.compile(r"^- (box_\S+) \((\w+)\) (in (\S+)( \(done\))?|outside every zone) at", re.M)


def problem_from_text(text: str) -> RegionProblem:
    """Read the region graph and box placement back from a prompt (raises ValueError if absent)."""
    reach = {m[1]: [z.strip() for z in m[2].split(",")] for m in _ARM_LINE.finditer(text)}
    cap = _CAP_LINE.search(text)
    if not reach or cap is None:
        raise ValueError("the text holds no BoxNet-3D scene description")
    zone_kind = {z: ("border" if z.startswith("border") else "region") for zs in reach.values() for z in zs}
    bowls = {m[1]: (m[2], m[3]) for m in _BOWL_LINE.finditer(text)}
    start: dict[str, str] = {}
    color: dict[str, str] = {}
    for m in _BOX_LINE.finditer(text):
        color[m[1]] = m[2]
        start[m[1]] = OFF if m[3] == "outside every zone" else (DONE if m[5] else m[4])
    return RegionProblem(reach=reach, zone_kind=zone_kind, bowl_zone={b: v[1] for b, v in bowls.items()},
                   bowl_color={b: v[0] for b, v in bowls.items()}, box_color=color, start=start,
                   capacity=int(cap[1]))



PROMPT_HEAD = """Robot arms stand in a row behind a table. Each arm can pick and place only inside its own \
workspace region and on the border zones it shares with its neighbours. Colour boxes lie on the \
table; each must end in the bowl of its own colour."""

PROMPT_RULES = """Action: pick_place(arm, box, destination). The arm picks the box from the zone where it \
lies and puts it into a bowl or onto a border zone; the arm must reach both the box's zone and the \
destination (a bowl counts as being in the zone it stands in). A box put into the bowl of its \
colour is finished and stays there. A workspace region is never a destination. Actions run one \
after another, in the order given.
Goal: every box in its bowl, with as few actions as possible.
Answer format: one action per line. For example, if box_red lay in region_1 and bowl_red stood in \
region_2, this would be a complete answer for that box:
pick_place(arm_1, box_red, border_1_2)
pick_place(arm_2, box_red, bowl_red)
Wrap the final answer in <<< and >>>."""


def format_actions(actions: list[PickPlace]) -> str:
    """The answer's text: one pick_place call per line."""
    return "\n".join(a.text() for a in actions)


_CALL = re.compile(r"pick_place\s*\(\s*([^,()]+?)\s*,\s*([^,()]+?)\s*,\s*([^,()]+?)\s*\)")


def _is_action_list(value: Any) -> bool:
    """Whether a JSON value has the shape of an answer: a list of actions, or an object holding one."""
    if isinstance(value, dict):
        value = value.get("actions", value.get("plan"))
    return isinstance(value, list) and all(isinstance(item, dict | list | tuple) for item in value)


def _name(value: Any) -> str:
    """A name as the rules compare it: NFKC-normalised, unquoted, lower case (every instance name is)."""
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"expected a name, got {value!r}")
    return canonical_text(value).strip().strip("'\"").strip().lower()


def parse_plan(text: str) -> Boxnet3dPlan | ParseError:
    """The actions of an answer: its pick_place calls, else the first JSON or Python-literal list of actions
    (objects with `arm`, `box`, `destination`, or triples); never raises."""
    try:
        body = extract_answer(text)
        calls = _CALL.findall(body)
        if calls:
            return Boxnet3dPlan(actions=[PickPlace(arm=_name(a), box=_name(b), destination=_name(d)) for a, b, d in calls])
        value = first_json_value(body, reject_duplicate_keys=True, accept=_is_action_list)
        items = value.get("actions", value.get("plan")) if isinstance(value, dict) else value
        if not isinstance(items, list):
            return ParseError(message="expected a list of pick_place actions")
        actions = []
        for item in items:
            if isinstance(item, dict):
                actions.append(PickPlace(arm=_name(item.get("arm")), box=_name(item.get("box")),
                                         destination=_name(item.get("destination", item.get("dest")))))
            elif isinstance(item, list | tuple) and len(item) == 3:
                actions.append(PickPlace(arm=_name(item[0]), box=_name(item[1]), destination=_name(item[2])))
            else:
                return ParseError(message=f"cannot read action {item!r}; expected pick_place(arm, box, destination)")
        return Boxnet3dPlan(actions=actions)
    except DuplicateKey as exc:
        return ParseError(code="duplicate_key", message=f"an object in the answer repeats the key {exc.key!r}")
    except Exception as exc:  # a parser turns any text into a verdict (deep nesting, NUL bytes, ...)
        return ParseError(message=f"no pick_place actions found: {str(exc)[:120] or type(exc).__name__}")
