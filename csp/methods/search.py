"""csp's generic search around a model's own successor function and goal test, run inside the sandbox.

This file is shipped into the sandbox beside the model's program (as `csp_search.py`) and imports
nothing of csp: the model's `initial_state()`, `successors(state)` (pairs of a step and the next
state; a step is one action text or a list of the action texts acting together) and `is_goal(state)`,
and optionally `heuristic(state)`, are searched with breadth-first search, or A* when a heuristic is
given (Katz et al., "Thought of Search", NeurIPS 2024). Node and time limits bound it; the outcome
is one JSON line after `MARK`, read back by `csp.methods.planning`.

`probe` is AutoToS's unit test harness (Cao et al. 2024): generic checks of the two functions and the
steps they offer on a walk from the initial state, which the harness compares with the task's own
step-wise simulator.
"""

from __future__ import annotations

import copy
import heapq
import itertools
import json
import time
from collections import deque
from collections.abc import Callable, Hashable
from typing import Any

MARK = "CSP_SEARCH_RESULT "


def freeze(value: Any) -> Hashable:
    """A hashable key for a state of any shape (lists, dicts and sets of hashable leaves)."""
    if isinstance(value, dict):
        return ("__dict__", tuple(sorted((freeze(k), freeze(v)) for k, v in value.items())))
    if isinstance(value, list | tuple):
        return tuple(freeze(v) for v in value)
    if isinstance(value, set | frozenset):
        return ("__set__", tuple(sorted(map(freeze, value), key=repr)))
    hash(value)  # an unhashable leaf is the model's error, named in the outcome
    return value


def step_texts(step: Any) -> list[str]:
    """A step as the list of its action texts."""
    return [str(step)] if isinstance(step, str) else [str(a) for a in step]


def _emit(outcome: dict[str, Any]) -> None:
    print(MARK + json.dumps(outcome), flush=True)


def search(space: dict[str, Any], max_nodes: int, max_seconds: float) -> None:
    """Search the model's functions in `space` (its globals) and print the outcome line."""
    started = time.monotonic()
    expanded = 0
    try:
        successors: Callable[[Any], Any] = space["successors"]
        is_goal: Callable[[Any], Any] = space["is_goal"]
        heuristic: Callable[[Any], Any] | None = space.get("heuristic")
        start = space["initial_state"]()
        counter = itertools.count()
        parents: dict[Hashable, tuple[Hashable | None, list[str]]] = {freeze(start): (None, [])}
        # Steps to each state by the best path found so far: A* reopens a state reached again more cheaply, so
        # its plan is optimal with an admissible heuristic (BFS reaches every state first by a shortest path).
        depth_of: dict[Hashable, int] = {freeze(start): 0}
        frontier: Any = ([(float(heuristic(start)), next(counter), 0, start)] if heuristic else deque([(0, start)]))
        while frontier:
            if heuristic:
                _f, _tie, depth, state = heapq.heappop(frontier)
            else:
                depth, state = frontier.popleft()
            key = freeze(state)
            if depth > depth_of[key]:
                continue  # a stale entry: the state was queued again by a shorter path
            if is_goal(state):
                plan: list[list[str]] = []
                while parents[key][0] is not None:
                    parent, step = parents[key]
                    plan.append(step)
                    key = parent
                _emit({"status": "found", "plan": plan[::-1], "expanded": expanded})
                return
            expanded += 1
            if expanded > max_nodes:
                _emit({"status": "node_limit", "expanded": expanded})
                return
            if time.monotonic() - started > max_seconds:
                _emit({"status": "time_limit", "expanded": expanded})
                return
            for step, after in successors(state):
                after_key = freeze(after)
                if depth + 1 >= depth_of.get(after_key, depth + 2):
                    continue
                depth_of[after_key] = depth + 1
                parents[after_key] = (key, step_texts(step))
                if heuristic:
                    heapq.heappush(frontier, (depth + 1 + float(heuristic(after)), next(counter), depth + 1, after))
                else:
                    frontier.append((depth + 1, after))
        _emit({"status": "exhausted", "expanded": expanded})
    except Exception as exc:  # the model's functions raised: its error is the outcome
        _emit({"status": "error", "expanded": expanded, "error": f"{type(exc).__name__}: {exc}"[:2000]})


def probe(space: dict[str, Any], depth: int) -> None:
    """Walk from the initial state by the first step offered, printing every state's offered steps and
    goal test, and the generic checks' failures (a non-boolean goal test, a successor that changes its
    input, a malformed pair)."""
    visits: list[dict[str, Any]] = []
    try:
        state = space["initial_state"]()
        for _ in range(depth + 1):
            before = copy.deepcopy(state)
            goal = space["is_goal"](state)
            if not isinstance(goal, bool):
                raise TypeError(f"is_goal returned {type(goal).__name__}, not bool")
            pairs = list(space["successors"](state))
            if freeze(state) != freeze(before):
                raise ValueError("successors changed the state it was given")
            for pair in pairs:
                if not (isinstance(pair, tuple | list) and len(pair) == 2):
                    raise TypeError(f"successors must yield (step, next_state) pairs, got {pair!r}"[:300])
                freeze(pair[1])
            visits.append({"goal": goal, "steps": [step_texts(p[0]) for p in pairs]})
            if goal or not pairs:
                break
            state = pairs[0][1]
        _emit({"status": "probed", "visits": visits})
    except Exception as exc:
        _emit({"status": "error", "visits": visits, "error": f"{type(exc).__name__}: {exc}"[:2000]})
