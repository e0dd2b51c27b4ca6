"""`paper` scoring against an independent re-statement of each released checker, instance by instance.

The re-statements below follow benchmark/run_*_RoboSteer_test.py of the paper's code (extraction
included) without sharing a line with csp.published.paper. Over the published instances (the
shared `dataset_gather` when present, else the small fixtures) each task gets a legal answer and
sampled mutations of it (dropped, swapped, duplicated, renamed, illegal, reformatted), and both
verdicts must agree, validity and cost, except on the documented differences:
- an answer on which the released checker raises must fail as `published_crash`;
- BoxLift: an assignment with a negative lifter index or a lifter listed twice, which the
  released checker rewards, is skipped by `paper` (the re-statement flags every such answer).
"""

from __future__ import annotations

import ast
import json
import os
import random
import re
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from csp.published.importer import distinct, formats
from csp.tasks import store
from csp.tasks.base import Scoring, get_task
from csp.tasks.blocksworld import search as blocksworld_search
from csp.tasks.boxlift.greedy import greedy_plan
from csp.tasks.gridworld.task import optimal_walk

FIXTURES = Path(__file__).parent / "fixtures" / "dataset_gather"
SHARED = Path(os.environ.get("CSP_PUBLISHED_DIR")
              or Path(__file__).resolve().parents[3] / "shared" / "published" / "dataset_gather")
ROOT = SHARED if SHARED.is_dir() else FIXTURES
MUTATIONS = 6  # sampled mutations per instance, beside the legal answer itself
SAMPLE = {"blocksworld": 30, "boxlift": 80, "gridworld": 80}  # instances per task at most, for a quick test


class Crash(Exception):
    """The released checker raises on this answer."""


def released_extract(text: str) -> str:
    """extract_and_check: the last marked span; without one, the re-extraction is the text itself."""
    found = re.findall(r"<<<(.*?)>>>", text, re.DOTALL)
    return found[-1] if found else text.strip()


# -- re-statements of the released checkers: (valid, cost) or Crash --------------------------------
def released_blocksworld(inst, text: str) -> tuple[bool, float | None]:
    stacks = {f"stack{k + 1}": list(s) for k, s in enumerate(inst.initial)}
    lines = released_extract(text).strip().split("\n")
    for line in lines:
        words = line.split()
        if len(words) != 6 or (words[0], words[2], words[4]) != ("Move", "from", "to"):
            return False, None
        src = words[3] if "stack" in words[3] else "stack" + words[3]
        dst = words[5] if "stack" in words[5] else "stack" + words[5]
        if src not in stacks or dst not in stacks or not stacks[src] or stacks[src][-1] != words[1]:
            return False, None
        stacks[dst].append(stacks[src].pop())
    goal = {f"stack{k + 1}": list(s) for k, s in enumerate(inst.goal) if s}
    done = {k: v for k, v in stacks.items() if v} == goal
    return done, float(len(lines)) if done else None


def released_boxlift(inst, text: str) -> tuple[bool, float | None, bool]:
    """Also says whether a quirk (negative index, lifter listed twice) was rewarded."""
    remaining, lifters, quirk, last = list(inst.boxes), list(inst.lifters), False, 0
    steps = released_extract(text).split("Step")[1:]
    for k in range(min(inst.step_budget, len(steps))):
        used: set[Any] = set()
        try:
            for weight, group in ast.literal_eval(steps[k].split(":")[1].strip()):
                if weight not in remaining or any(j >= len(lifters) for j in group) or any(j in used for j in group):
                    continue
                if sum(lifters[j] for j in group) < weight:
                    continue
                quirk = quirk or any(j < 0 for j in group) or len(set(group)) != len(list(group))
                remaining.remove(weight)
                used.update(group)
                last = k + 1
        except Exception:
            return False, None, quirk
    return not remaining, float(last) if not remaining else None, quirk


def released_boxnet(inst, text: str) -> tuple[bool, float | None]:
    number, action = re.compile(r"\d+\.?\d*"), re.compile(r"move\((.*?),\s(.*?)\)")
    try:
        plan = json.loads(released_extract(text))
        for step in plan:
            for key, value in step.items():
                tuple(map(float, number.findall(key)))
                action.match(value)
    except Exception:
        return False, None
    state = {f"{r + 0.5}_{c + 0.5}": [] for r in range(inst.rows) for c in range(inst.cols)}
    for kind, where in (("box", inst.boxes), ("target", inst.targets)):
        for colour, (x, y) in where.items():
            state[f"{float(x)}_{float(y)}"].append(f"{kind}_{colour}")
    try:
        for step in plan:
            moves = {}
            for key, value in step.items():
                found = action.match(value)
                if found:
                    item, place = found.groups()
                    moves[tuple(map(float, number.findall(key)))] = (item, tuple(map(float, number.findall(place)))
                                                                     if "square" in place else place)
            for arm, (item, place) in moves.items():
                here = state[f"{arm[0]}_{arm[1]}"]
                if (item in here and isinstance(place, str) and place in here and item.startswith("box_")
                        and place.startswith("target_") and item[4:] == place[7:]):
                    here.remove(item)
                    here.remove(place)
                elif item in here and isinstance(place, tuple):
                    if ((abs(arm[0] - place[0]) == 0 and abs(arm[1] - place[1]) == 1)
                            or (abs(arm[0] - place[0]) == 1 and abs(arm[1] - place[1]) == 0)):
                        here.remove(item)
                        state[f"{place[0]}_{place[1]}"].append(item)
    except (KeyError, IndexError) as exc:
        raise Crash from exc
    done = not any(state.values())
    return done, float(len(plan)) if done else None


def _adjacent_cells(rows: int, cols: int) -> dict[str, list[str]]:
    return {f"C{r},{c}": [f"C{a},{b}" for a, b in ((r, c - 1), (r, c + 1), (r - 1, c), (r + 1, c))
                          if 1 <= a <= rows and 1 <= b <= cols]
            for r in range(1, rows + 1) for c in range(1, cols + 1)}


def released_boxnet_v2(inst, text: str) -> tuple[bool, float | None]:
    response = released_extract(text)

    def first_marked(t: str) -> str:
        found = re.findall(r"<<<(.*?)>>>", t, re.DOTALL)
        if not found:
            raise ValueError("no markers")
        return found[0].strip()

    plan: Any = None
    readable = False
    for attempt in (lambda: json.loads(first_marked(response)), lambda: json.loads(response),
                    lambda: json.loads(first_marked(response.strip()))):
        try:
            plan, readable = attempt(), True
            break
        except Exception:
            continue
    if not readable:
        return False, None
    try:
        len(plan)
    except TypeError as exc:
        raise Crash from exc
    boxes = set(inst.initial)
    if (not isinstance(plan, list) or len(plan) < 2 or any(not isinstance(s, dict) or set(s) != boxes for s in plan)
            or plan[0] != inst.initial or plan[-1] != inst.goal):
        return False, None
    table = _adjacent_cells(inst.rows, inst.cols)
    for before, after in zip(plan, plan[1:], strict=False):
        leaving: Counter = Counter()
        for box in inst.initial:
            a, b = before.get(box), after.get(box)
            if a == "goal" and b != "goal":
                return False, None
            if a != b:
                leaving[a] += 1
                if b == "goal":
                    if a != inst.goal[box]:
                        return False, None
                elif a not in table or b not in table.get(a, []):
                    return False, None
        if any(n > 1 for n in leaving.values()):
            return False, None
    return True, float(len(plan))


def released_gridworld(inst, text: str) -> tuple[bool, float | None]:
    try:
        try:
            plan = ast.literal_eval(text)
        except (ValueError, SyntaxError):
            found = re.findall(r"<<<(.*?)>>>", text, re.DOTALL)
            try:
                plan = ast.literal_eval(found[0].strip() if found else "[]")
            except (ValueError, SyntaxError):
                return False, None
    except Exception as exc:
        raise Crash from exc
    if not isinstance(plan, list) or not plan or any(not isinstance(c, str) for c in plan) or plan[0] != inst.start:
        return False, None
    table = _adjacent_cells(inst.rows, inst.cols)
    for a, b in zip(plan, plan[1:], strict=False):
        if b not in table[a] or b in inst.obstacles:
            return False, None
    done = set(inst.goals) <= set(plan)
    return done, float(len(plan) - 1) if done else None


# -- legal answers ----------------------------------------------------------------------------
def legal_blocksworld(inst) -> list[str]:
    ints = lambda stacks: tuple(tuple(ord(b) - 65 for b in s) for s in stacks)  # noqa: E731
    # Weighted A* returns its first plan, so the answer (and the test) does not depend on the machine's speed.
    found = blocksworld_search.astar(ints(inst.initial), ints(inst.goal_stacks()), time_limit=30.0, weight=3.0)
    return [f"Move {chr(65 + b)} from {s + 1} to {d + 1}" for b, s, d in found.moves]


def legal_boxlift(inst) -> list[list[tuple[int, list[int]]]]:
    return greedy_plan(inst.boxes, inst.lifters)


def _path(a: tuple[int, int], b: tuple[int, int]) -> list[tuple[int, int]]:
    cells, (r, c) = [], a
    while (r, c) != b:
        r, c = (r + (b[0] > r) - (b[0] < r), c) if r != b[0] else (r, c + (b[1] > c) - (b[1] < c))
        cells.append((r, c))
    return cells


def legal_boxnet(inst) -> list[dict[str, str]]:
    steps = []
    for colour, (bx, by) in inst.boxes.items():
        here = (int(bx - 0.5), int(by - 0.5))
        target = tuple(int(v - 0.5) for v in inst.targets[colour])
        for nxt in _path(here, target):
            steps.append({f"Agent[{here[0] + 0.5}, {here[1] + 0.5}]":
                          f"move(box_{colour}, square[{nxt[0] + 0.5}, {nxt[1] + 0.5}])"})
            here = nxt
        steps.append({f"Agent[{here[0] + 0.5}, {here[1] + 0.5}]": f"move(box_{colour}, target_{colour})"})
    return steps


def legal_boxnet_v2(inst) -> list[dict[str, str]]:
    state = dict(inst.initial)
    states = [dict(state)]
    for box in inst.initial:
        at = lambda name: tuple(int(v) for v in name[1:].split(","))  # noqa: E731
        for r, c in _path(at(state[box]), at(inst.goal[box])):
            state[box] = f"C{r},{c}"
            states.append(dict(state))
    return states


# -- mutations: each takes the legal answer and a random source, returns answer text -----------------
def _swap(items: list, rng: random.Random) -> list:
    items = list(items)
    if len(items) > 1:
        k = rng.randrange(len(items) - 1)
        items[k], items[k + 1] = items[k + 1], items[k]
    return items


def _drop(items: list, rng: random.Random) -> list:
    return [x for k, x in enumerate(items) if k != rng.randrange(len(items))] if items else items


def _dup(items: list, rng: random.Random) -> list:
    if not items:
        return items
    k = rng.randrange(len(items))
    return items[: k + 1] + items[k:]


def _wrap(body: str, rng: random.Random) -> str:
    return rng.choice([f"<<<{body}>>>", f"<<<\n{body}\n>>>", body, f"Plan:\n<<<{body}>>>\nI used <<< and >>>.",
                       f"<<<```\n{body}\n```>>>", f"Costs [1, 1.05] aside, <<<{body}>>>", f"<<<draft>>> <<<{body}>>>"])


def blocksworld_texts(inst, rng: random.Random) -> list[str]:
    lines = legal_blocksworld(inst)
    n = len(inst.initial)
    spell = [lambda m: m.replace("from ", "from stack"), lambda m: m.replace("Move ", "move "),
             lambda m: m[:5] + m[5].lower() + m[6:], lambda m: m + ".", lambda m: "- **" + m + "**",
             lambda m: "1. " + m, lambda m: m.replace(" to ", " to 0"), lambda m: m.replace("from ", "from stack ")]
    def illegal(ls):
        k = rng.randrange(len(ls))
        w = ls[k].split()
        w[5] = str(rng.choice([x for x in range(1, n + 2)]))
        return ls[:k] + [" ".join(w)] + ls[k + 1:]
    variants = [
        lambda: _drop(lines, rng), lambda: _swap(lines, rng), lambda: _dup(lines, rng), lambda: illegal(lines),
        lambda: [rng.choice(spell)(m) if rng.random() < 0.3 else m for m in lines],
        lambda: ["Move sequence from start to goal:", *lines], lambda: lines[:1] + [""] + lines[1:],
    ]
    texts = ["<<<" + "\n".join(lines) + ">>>"]
    texts += [_wrap("\n".join(rng.choice(variants)()), rng) for _ in range(MUTATIONS)]
    return texts


def boxlift_texts(inst, rng: random.Random) -> list[str]:
    plan = legal_boxlift(inst)
    m = len(inst.lifters)

    def render(steps, label="Step {}: ", end=""):
        return "\n".join(label.format(k) + "[" + ", ".join(f"({w}, {list(g)})" for w, g in s) + "]" + end
                         for k, s in enumerate(steps, 1))

    def touch(steps, change):
        steps = [list(s) for s in steps]
        k = rng.randrange(len(steps))
        if steps[k]:
            j = rng.randrange(len(steps[k]))
            steps[k][j] = change(*steps[k][j])
        return steps
    variants = [
        lambda: render(_drop(plan, rng)), lambda: render(_swap(plan, rng)), lambda: render(_dup(plan, rng)),
        lambda: render(touch(plan, lambda w, g: (w, [*g, rng.choice([m, -1, g[0]])]))),
        lambda: render(touch(plan, lambda w, g: (w, [rng.randrange(m)]))),
        lambda: render(touch(plan, lambda w, g: (float(w), g))),
        lambda: render(touch(plan, lambda w, g: (w + 1, g))),
        lambda: render(plan, "step {}: "), lambda: render(plan, "**Step {}:** "), lambda: render(plan, end=","),
        lambda: render([s[:1] for s in plan] + [s[1:] for s in plan]),
    ]
    return ["<<<" + render(plan) + ">>>"] + [_wrap(rng.choice(variants)(), rng) for _ in range(MUTATIONS)]


def _render_steps(steps: list[dict[str, str]]) -> str:
    return "[" + ", ".join("{" + ", ".join(f"{json.dumps(k)}: {json.dumps(v)}" for k, v in s.items()) + "}"
                           for s in steps) + "]"


def boxnet_texts(inst, rng: random.Random) -> list[str]:
    steps = legal_boxnet(inst)

    def respell(text):
        return rng.choice([text.replace(", square", ",square"), text.replace("Agent[", "agent["),
                           text.replace('"', "'"), text.replace("0.5, ", "0.50, "), text.replace("move(", "Move(")])

    def illegal(ss):
        ss = [dict(s) for s in ss]
        k = rng.randrange(len(ss))
        key = next(iter(ss[k]))
        ss[k][key] = rng.choice(["move(box_red, target_blue)", "move(box_blue, square[9.5, 9.5])",
                                 ss[k][key].replace("square[", "square[1")])
        if rng.random() < 0.3:
            ss[k] = {f"Agent[{inst.rows + 0.5}, 0.5]": "move(box_red, target_red)"}
        return ss
    merged = [dict(a, **b) for a, b in zip(steps[::2], steps[1::2], strict=False)]
    variants = [lambda: _render_steps(_drop(steps, rng)), lambda: _render_steps(_swap(steps, rng)),
                lambda: _render_steps(_dup(steps, rng)), lambda: _render_steps(illegal(steps)),
                lambda: respell(_render_steps(steps)), lambda: _render_steps(merged)]
    return ["<<<" + _render_steps(steps) + ">>>"] + [_wrap(rng.choice(variants)(), rng) for _ in range(MUTATIONS)]


def boxnet_v2_texts(inst, rng: random.Random) -> list[str]:
    states = legal_boxnet_v2(inst)
    boxes = list(inst.initial)

    def touch(ss, change):
        ss = [dict(s) for s in ss]
        k = rng.randrange(len(ss))
        ss[k] = change(ss[k])
        return ss
    variants = [
        lambda: _render_steps(_drop(states, rng)), lambda: _render_steps(_swap(states, rng)),
        lambda: _render_steps(_dup(states, rng)),
        lambda: _render_steps(touch(states, lambda s: {**s, rng.choice(boxes): f"C{inst.rows},{inst.cols}"})),
        lambda: _render_steps(touch(states, lambda s: {("Box" + b[3:] if b == boxes[0] else b): c
                                                       for b, c in s.items()})),
        lambda: _render_steps(states).replace(",", ", ").replace(", ", ",", 1),
        lambda: _render_steps(states).replace('"', "'"),
        lambda: _render_steps(touch(states, lambda s: {**s, boxes[0]: "goal"})),
        lambda: _render_steps([states[0], states[-1]]),
    ]
    return ["<<<" + _render_steps(states) + ">>>"] + [_wrap(rng.choice(variants)(), rng) for _ in range(MUTATIONS)]


def gridworld_texts(inst, rng: random.Random) -> list[str]:
    walk = optimal_walk(inst)
    through = optimal_walk(inst.model_copy(update={"obstacles": []}))
    variants = [
        lambda: json.dumps(_drop(walk, rng)), lambda: json.dumps(_swap(walk, rng)), lambda: json.dumps(_dup(walk, rng)),
        lambda: json.dumps([c.replace("C", "C0") if rng.random() < 0.3 else c for c in walk]),
        lambda: json.dumps([c.replace(",", ", ") if rng.random() < 0.3 else c for c in walk]),
        lambda: json.dumps(through), lambda: repr(walk), lambda: repr(tuple(walk)), lambda: json.dumps(walk[::-1]),
    ]
    return [json.dumps(walk)] + [_wrap(rng.choice(variants)(), rng) for _ in range(MUTATIONS)]


CASES: dict[str, tuple[Callable, Callable]] = {
    "blocksworld": (blocksworld_texts, released_blocksworld),
    "boxlift": (boxlift_texts, released_boxlift),
    "boxnet": (boxnet_texts, released_boxnet),
    "boxnet_v2": (boxnet_v2_texts, released_boxnet_v2),
    "gridworld": (gridworld_texts, released_gridworld),
}


def published_instances(task: str) -> list:
    found, _dropped = distinct(formats()[task].read(ROOT, store.load_spec(task)).found)
    instances = [f.instance for f in found]
    limit = SAMPLE.get(task)
    if limit and len(instances) > limit:
        stride = len(instances) / limit
        instances = [instances[int(k * stride)] for k in range(limit)]
    return instances


def compare(task: str, instances: list) -> dict[str, Any]:
    """Both verdicts on every answer: counts and the disagreements (each with its reason)."""
    make_texts, released = CASES[task]
    ours = get_task(task)
    rows = {"answers": 0, "agree": 0, "accepted": 0, "crash": 0, "quirk": 0, "disagree": []}
    for inst in instances:
        rng = random.Random(f"{task}:{inst.id}")
        for text in make_texts(inst, rng):
            rows["answers"] += 1
            verdict = ours.check(inst, text, Scoring.PAPER)
            try:
                outcome = released(inst, text)
            except Crash:
                rows["crash"] += 1
                if verdict.code == "published_crash":
                    rows["agree"] += 1
                else:
                    rows["disagree"].append((inst.id, text, "crash", verdict.code))
                continue
            valid, cost = outcome[0], outcome[1]
            quirk = len(outcome) > 2 and outcome[2]
            rows["accepted"] += valid
            if (verdict.valid, verdict.metrics.get("cost") if verdict.valid else None) == (valid, cost):
                rows["agree"] += 1
            elif quirk and valid and not verdict.valid:
                rows["quirk"] += 1  # documented: paper skips what the released checker rewards
            else:
                rows["disagree"].append((inst.id, text, (valid, cost), (verdict.code, verdict.metrics.get("cost"))))
    return rows


@pytest.mark.parametrize("task", sorted(CASES))
def test_paper_agrees_with_the_released_checker_on_every_answer(task):
    rows = compare(task, published_instances(task))
    assert not rows["disagree"], rows["disagree"][:3]
    # The mutations exercise both verdicts, so the agreement pins accept and reject rules alike.
    assert 0 < rows["accepted"] < rows["answers"], rows
