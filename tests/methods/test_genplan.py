"""Generalized planning: the oracle on every discrete task, its refusals, each kind of training feedback from a
scripted model, the one program shared by a run's instances, and a program that fails on test instances."""

from __future__ import annotations

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.dummies import DummyLM

from csp.methods import build_method
from csp.methods.genplan import GeneralizedPlanning
from csp.methods.planning import MethodDoesNotApply
from csp.tasks.base import ClosedLoopTask, all_task_names, get_task
from csp.tasks.store import load_instances, load_spec, training_problems

DISCRETE = [t for t in all_task_names() if not get_task(t).motion and not isinstance(get_task(t), ClosedLoopTask)]
MOTION = [t for t in all_task_names() if get_task(t).motion]
CLOSED_LOOP = [t for t in all_task_names() if isinstance(get_task(t), ClosedLoopTask) and not get_task(t).motion]
GRID = get_task("gridworld")
GRID_TEST = load_instances("gridworld")[:2]
TRAIN = training_problems("gridworld")

# A general Gridworld planner, as a model would write it from the questions: BFS over (cell, goals visited).
GENERAL = r'''
import json, re, sys
from collections import deque
q = sys.stdin.read()
rows, cols = map(int, re.search(r"(\d+) rows and (\d+) columns", q).groups())
cells = lambda line: {tuple(map(int, m)) for m in re.findall(r"C(\d+),(\d+)", line)}
line = lambda head: next((l for l in q.splitlines() if l.startswith(head)), "")
obstacles, goals, (start,) = cells(line("Obstacles")), frozenset(cells(line("Goals"))), cells(line("Start"))
first = (start, frozenset({start}) & goals)
parent = {first: None}
todo = deque([first])
while todo:
    here = todo.popleft()
    if here[1] == goals:
        break
    (r, c), seen = here
    for nxt in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
        if 1 <= nxt[0] <= rows and 1 <= nxt[1] <= cols and nxt not in obstacles:
            state = (nxt, seen | ({nxt} & goals))
            if state not in parent:
                parent[state] = here
                todo.append(state)
walk = []
while here is not None:
    walk.append("C%d,%d" % here[0])
    here = parent[here]
print("<<<" + json.dumps(walk[::-1]) + ">>>")
'''


def reply(code: str) -> dict[str, str]:
    return {"reasoning": "visit goals by BFS over (cell, goals seen)", "program": f"```python\n{code}\n```"}


def evaluate(method: GeneralizedPlanning, instances, replies):
    lm = DummyLM(replies)
    results = []
    with dspy.context(lm=lm, adapter=ChatAdapter()):
        for instance in instances:
            copy = method.deepcopy()  # as the evaluator does, per instance
            results.append(copy(question=GRID.prompt(instance), problem=instance))
    return results, lm


def test_the_train_split_is_new_and_distinct_from_the_test_instances():
    test_keys = {GRID.symmetry_key(i) for i in load_instances("gridworld")}
    assert "train" in load_spec("gridworld").splits and len(TRAIN) == 2
    assert all(p.id.startswith("train_") and GRID.symmetry_key(p) not in test_keys for p in TRAIN)


# The oracle's table prompts all 140 test instances of a family; a PDDL family's prompt reads its problem
# through unified-planning, seconds a family, so those cells run with the slow set.
@pytest.mark.parametrize("task_name", [pytest.param(t, marks=pytest.mark.slow)
                                       if t.startswith("pddl_") else t for t in DISCRETE])
def test_the_oracle_solves_every_discrete_task(task_name, oracle_verdict):
    result, verdict, instance = oracle_verdict("genplan", task_name)
    assert result.stop_reason == "answered" and verdict.valid and verdict.metrics["cost"] == instance.reference.cost


@pytest.mark.parametrize("task_name", MOTION)
def test_a_motion_task_is_refused_in_one_line(task_name):
    with pytest.raises(MethodDoesNotApply, match=f"genplan needs a discrete task; {task_name}'s plans"):
        build_method({"name": "genplan"}, get_task(task_name))


@pytest.mark.parametrize("task_name", CLOSED_LOOP)
def test_a_closed_loop_task_is_refused_in_one_line(task_name):
    with pytest.raises(MethodDoesNotApply, match=f"{task_name} is evaluated in a closed loop"):
        build_method({"name": "genplan"}, get_task(task_name))


def test_one_program_is_written_for_the_run_and_amortised_over_its_instances():
    (first, second), lm = evaluate(GeneralizedPlanning(GRID), GRID_TEST, [reply(GENERAL)])
    assert len(lm.history) == 1  # the second instance made no call
    assert first.extra["general_program"] == "written here" and second.extra["general_program"] == "shared"
    assert [s.phase for s in first.trace] == ["train", "train", "test"] and [s.phase for s in second.trace] == ["test"]
    for result, instance in zip((first, second), GRID_TEST, strict=True):
        verdict = GRID.check(instance, result.answer)
        assert result.stop_reason == "answered" and verdict.metrics["cost"] == instance.reference.cost


@pytest.mark.parametrize(("bad", "reason", "says"), [
    ("raise SystemExit(__import__('sys').stdin.read()[:0] + 'no parser yet')", "program_error", "no parser yet"),
    ("while True:\n    pass", "time_limit", "stopped (time_limit)"),
    ("print('the robot should go right')", "no_answer", "printed no answer"),
    ("print('<<<[\"C1,1\"]>>>')", "wrong_plan", "the plan is invalid"),
])
def test_each_kind_of_training_feedback_reaches_the_next_round(bad, reason, says):
    method = GeneralizedPlanning(GRID, timeout_s=1.0)
    (result,), lm = evaluate(method, GRID_TEST[:1], [reply(bad), reply(GENERAL)])
    first = next(s for s in result.trace if s.phase == "train")
    assert first.reason == reason and says in first.feedback
    assert says in lm.history[1]["messages"][-1]["content"]
    assert result.stop_reason == "answered" and result.extra["train_rounds"] == 2


def test_a_program_right_on_train_fails_on_test_instances_as_wrong_plan():
    answers = {GRID.prompt(p).strip(): f"<<<{GRID.solve(p).answer}>>>" for p in TRAIN}
    overfit = f"import sys\nprint({answers!r}.get(sys.stdin.read().strip(), '<<<[\"C1,1\"]>>>'))"
    results, lm = evaluate(GeneralizedPlanning(GRID), GRID_TEST, [reply(overfit)])
    assert len(lm.history) == 1 and [r.stop_reason for r in results] == ["wrong_plan", "wrong_plan"]


def test_no_program_after_every_round():
    (result,), lm = evaluate(GeneralizedPlanning(GRID, max_rounds=2), GRID_TEST[:1],
                             [{"reasoning": "hmm", "program": "no code"}] * 2)
    assert result.stop_reason == "no_program" and len(lm.history) == 2


def test_the_program_sees_no_more_of_the_benchmark_than_csp_programs():
    peek = ("import importlib.util, os\nfound = [m for m in ('csp', 'hydra', 'up_fast_downward') if importlib.util.find_spec(m)]\n"
            "print('PEEK', found, sorted(os.listdir('.')), os.path.exists('/readonly'))\n")
    (result,), _ = evaluate(GeneralizedPlanning(GRID, max_rounds=1), GRID_TEST[:1], [reply(peek)])
    runs = [s.execution.stdout.strip() for s in result.trace if s.execution is not None]
    assert runs == ["PEEK [] ['main.py'] False"] * 2, runs  # the first training problem (it fails there) and the test
