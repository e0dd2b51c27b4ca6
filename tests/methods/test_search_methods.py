"""Thought of Search and AutoToS: the oracle on every task they apply to, their refusals, each failure mode from a
scripted model's functions, AutoToS's repair from the simulator's feedback, and what the sandbox shows them."""

from __future__ import annotations

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.dummies import DummyLM

from csp.methods import build_method
from csp.methods.autotos import TEST_SOURCE, AutoToS
from csp.methods.planning import MethodDoesNotApply
from csp.methods.tos import ThoughtOfSearch
from csp.tasks.base import all_task_names, get_task
from csp.tasks.store import load_instances

GRID = get_task("gridworld")
GRID_I = load_instances("gridworld")[0]
DISCRETE = [t for t in all_task_names() if not get_task(t).motion]
MOTION = [t for t in all_task_names() if get_task(t).motion]

# A correct model's functions for GRID_I, written from its question.
GRID_FUNCTIONS = """
ROWS, COLS = 4, 4
OBSTACLES = {(1, 1), (1, 3), (2, 3), (4, 1), (4, 2)}
GOALS = frozenset({(1, 4), (2, 2), (3, 1), (3, 3)})
START = (2, 4)
MOVES = MOVES_HERE

def initial_state():
    return (START, frozenset({START} & GOALS))

def successors(state):
    (r, c), seen = state
    out = []
    for dr, dc in MOVES:
        cell = (r + dr, c + dc)
        if 1 <= cell[0] <= ROWS and 1 <= cell[1] <= COLS and cell not in OBSTACLES:
            out.append((f"C{cell[0]},{cell[1]}", (cell, seen | ({cell} & GOALS))))
    return out

def is_goal(state):
    return GOALS <= state[1]
"""
FOUR = "[(-1, 0), (1, 0), (0, -1), (0, 1)]"
# Functions whose successors change the (mutable) state they are given, which AutoToS's generic check catches.
MUTATING = """
_successors = successors
def initial_state():
    return [START, set({START} & GOALS)]
def successors(state):
    state[1].add((0, 0))
    return _successors((state[0], frozenset(state[1])))
"""


def functions(moves: str = FOUR, extra: str = "") -> dict[str, str]:
    return {"reasoning": "cells and goals seen", "program": f"```python\n{GRID_FUNCTIONS.replace('MOVES_HERE', moves)}{extra}```"}


def scripted(method: dspy.Module, replies: list[dict[str, str]]):
    lm = DummyLM(replies)
    with dspy.context(lm=lm, adapter=ChatAdapter()):
        return method(question=GRID.prompt(GRID_I), problem=GRID_I), lm


@pytest.mark.parametrize("kind", ["tos", "autotos"])
@pytest.mark.parametrize("task_name", DISCRETE)
def test_the_oracle_solves_every_discrete_task(kind, task_name, oracle_verdict):
    result, verdict, instance = oracle_verdict(kind, task_name)
    assert result.stop_reason == "goal" and verdict.valid and verdict.metrics["cost"] == instance.reference.cost


@pytest.mark.parametrize("kind", ["tos", "autotos"])
@pytest.mark.parametrize("task_name", MOTION)
def test_a_motion_task_is_refused_in_one_line(kind, task_name):
    with pytest.raises(MethodDoesNotApply, match=f"{kind} needs a finite set of actions") as refused:
        build_method({"name": kind}, get_task(task_name))
    assert "\n" not in str(refused.value)


@pytest.mark.parametrize("extra", [
    "",  # breadth-first search
    # A* with an admissible heuristic: every goal left needs a move of its own
    "def heuristic(state):\n    return len(GOALS - state[1])\n",
])
def test_a_correct_model_is_searched_to_an_optimal_plan(extra):
    result, _ = scripted(ThoughtOfSearch(GRID), [functions(extra=extra)])
    verdict = GRID.check(GRID_I, result.answer)
    assert result.stop_reason == "goal" and verdict.valid and verdict.metrics["cost"] == GRID_I.reference.cost


@pytest.mark.parametrize(("reply", "settings", "reason"), [
    ({"reasoning": "no code", "program": "I would search the grid."}, {}, "no_code"),
    (functions(extra="def is_goal(state):\n    raise KeyError('goal')\n"), {}, "program_error"),
    (functions(moves="[(1, 0), (0, 1)]"), {}, "search_exhausted"),
    (functions(moves="[(-1, 0), (1, 0), (0, -1), (0, 1), (0, -2)]"), {}, "unsound_successors"),
    (functions(extra="def is_goal(state):\n    return True\n"), {}, "wrong_goal_test"),
    (functions(), {"max_nodes": 3}, "node_limit"),
    (functions(extra="import time\n_s = successors\ndef successors(state):\n    time.sleep(0.05)\n"
                     "    return _s(state)\n"), {"search_s": 0.2}, "time_limit"),
    (functions(extra="def successors(state):\n    while True:\n        pass\n"), {"timeout_s": 0.5}, "time_limit"),
])
def test_each_failure_of_the_functions_is_a_reason_code(reply, settings, reason):
    result, _ = scripted(ThoughtOfSearch(GRID, **settings), [reply])
    assert result.stop_reason == reason and not GRID.check(GRID_I, result.answer).valid


@pytest.mark.parametrize(("reply", "reason", "says"), [
    (functions(moves="[(1, 0), (0, 1)]"), "incomplete_successors", "misses the legal action"),
    (functions(moves="[(-1, 0), (1, 0), (0, -1), (0, 1), (2, 0)]"), "unsound_successors", "not a legal action"),
    (functions(extra="def is_goal(state):\n    return True\n"), "wrong_goal_test", "not a goal state"),
    (functions(extra="def is_goal(state):\n    return 1\n"), "program_error", "not bool"),
    (functions(extra=MUTATING), "program_error", "successors changed the state it was given"),
    (functions(extra="_s = successors\ndef successors(state):\n    return [step for step, _ in _s(state)]\n"),
     "program_error", "successors must yield (step, next_state) pairs"),
])
def test_autotos_feeds_back_each_failed_unit_test_and_repairs(reply, reason, says):
    result, lm = scripted(AutoToS(GRID, max_rounds=2), [reply, functions()])
    tests = [s for s in result.trace if s.phase == "unit_tests"]
    assert tests[0].reason == reason and says in tests[0].feedback
    assert says in lm.history[1]["messages"][-1]["content"]  # the feedback reached the second write
    assert result.stop_reason == "goal" and result.rounds == 2 and GRID.check(GRID_I, result.answer).valid
    assert result.extra["test_transitions"] == TEST_SOURCE


def test_autotos_gives_up_after_its_rounds_with_the_last_reason():
    result, lm = scripted(AutoToS(GRID, max_rounds=2), [functions(moves="[(1, 0)]")] * 2)
    assert result.stop_reason == "incomplete_successors" and len(lm.history) == 2 and result.answer == ""


def test_the_functions_see_no_more_of_the_benchmark_than_csp_programs():
    probe = ("import importlib.util, os\nPEEK = [m for m in ('csp', 'hydra', 'up_fast_downward') if importlib.util.find_spec(m)]\n"
             "print('PEEK', PEEK, sorted(os.listdir('.')), os.path.exists('/readonly'))\n")
    result, _ = scripted(ThoughtOfSearch(GRID), [functions(extra=probe)])
    line = next(ln for ln in result.trace[0].execution.stdout.splitlines() if ln.startswith("PEEK"))
    assert line == "PEEK [] ['csp_search.py', 'main.py'] False", line
