"""LLM+P: the oracle on every task with a PDDL encoding, its refusals, each failure mode from a scripted model's
PDDL (with the planner's own message), and what the planner's sandbox is shown."""

from __future__ import annotations

import re

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.dummies import DummyLM

from csp import sandbox
from csp.methods import build_method
from csp.methods.llm_pddl import LlmPlusP, planner_dir, planner_reason
from csp.methods.planning import MethodDoesNotApply
from csp.tasks.base import all_task_names, get_task
from csp.tasks.offers import EncodingError
from csp.tasks.pddl.encoding import encoding_of
from csp.tasks.store import load_instances

ENCODED = [t for t in all_task_names() if encoding_of(get_task(t)) is not None]
NOT_ENCODED = [t for t in all_task_names() if t not in ENCODED]
GRID = get_task("gridworld")
GRID_ENCODING = encoding_of(GRID)
assert GRID_ENCODING is not None
GRID_I = load_instances("gridworld")[0]
GOOD = GRID_ENCODING.problem(GRID_I)
BIG = GRID_ENCODING.problem(GRID_I.model_copy(update={
    "rows": 20, "cols": 20, "obstacles": [], "start": "C1,1",
    "goals": [f"C{r},{c}" for r, c in [(20, 20), (1, 20), (20, 1), (10, 10), (3, 17), (17, 3), (5, 2), (2, 9), (12, 12),
                                       (9, 5), (15, 8), (8, 15), (18, 11), (6, 13)]]}))


def test_the_encoded_tasks_are_the_pddl_families_blocksworld_and_gridworld():
    assert {"blocksworld", "gridworld"} <= set(ENCODED) and all(
        t in ENCODED for t in all_task_names() if t.startswith("pddl_"))


@pytest.mark.parametrize("task_name", ENCODED)
def test_the_oracle_solves_every_encoded_task(task_name, oracle_verdict):
    result, verdict, instance = oracle_verdict("llm_pddl", task_name)
    assert result.stop_reason == "goal" and verdict.valid and verdict.metrics["cost"] == instance.reference.cost


@pytest.mark.parametrize("task_name", NOT_ENCODED)
def test_a_task_without_an_encoding_is_refused_in_one_line(task_name):
    with pytest.raises(MethodDoesNotApply, match=f"llm_pddl needs a PDDL encoding of the task; {task_name} ships none"):
        build_method({"name": "llm_pddl"}, get_task(task_name))


def scripted(pddl: str, **settings):
    with dspy.context(lm=DummyLM([{"problem_pddl": pddl}]), adapter=ChatAdapter()):
        return LlmPlusP(GRID, **settings)(question=GRID.prompt(GRID_I), problem=GRID_I)


def test_a_correct_problem_gives_an_optimal_plan_through_the_encoding():
    result = scripted(f"```pddl\n{GOOD}```")
    assert result.stop_reason == "goal" and GRID.check(GRID_I, result.answer).metrics["cost"] == GRID_I.reference.cost


@pytest.mark.parametrize(("pddl", "settings", "reason", "says"), [
    ("I cannot write PDDL.", {}, "no_problem", None),
    (GOOD.replace("(:init", "(:init (at)", 1), {}, "pddl_parse_error", "at"),
    (GOOD.replace("(visited c2_4)", "(visited c2_4) (nonsense c2_4)", 1), {}, "pddl_parse_error", "nonsense"),
    (re.sub(r"\(adjacent [^)]*\)", "", GOOD), {}, "unsolvable", None),
    (GOOD.replace("(at c2_4)", "(at c2_4)\n    (adjacent c2_4 c3_1) (adjacent c3_1 c2_4)", 1), {}, "wrong_encoding", None),
    (BIG, {"timeout_s": 1.0}, "planner_limit", None),  # a short sandbox: the planner's limit is cut to fit in it
    (BIG, {"planner_s": 1}, "planner_limit", None),  # the planner's own limit: 20 x 20 cells, 14 goals
])
def test_each_failure_of_the_problem_is_a_reason_code(pddl, settings, reason, says):
    result = scripted(pddl, **settings)
    step = result.trace[0]
    assert result.stop_reason == reason and not GRID.check(GRID_I, result.answer).valid, (step.reason, step.execution)
    if says:
        assert says in result.extra["planner_message"], result.extra


def test_a_plan_outside_the_encoding_is_a_wrong_encoding(monkeypatch):
    monkeypatch.setattr(type(GRID_ENCODING), "answer", lambda *_: (_ for _ in ()).throw(EncodingError("not a cell")))
    assert scripted(GOOD).stop_reason == "wrong_encoding"


def test_the_planners_sandbox_is_shown_fast_downward_alone(monkeypatch):
    seen = []
    real = sandbox.run
    monkeypatch.setattr(sandbox, "run", lambda code, **kw: seen.append(kw) or real(code, **kw))
    scripted(GOOD)
    (call,) = seen
    assert call["config"].readonly_paths == [planner_dir()] and planner_dir().parts[-2:] == ("up_fast_downward", "downward")
    assert set(call["files"]) == {"domain.pddl", "problem.pddl", "search.json"}


@pytest.mark.parametrize(("exit_code", "reason"), [(23, "planner_limit"), (232, "planner_limit"), (247, "planner_limit"),
                                                   (31, "pddl_parse_error"), (34, "pddl_unsupported"), (11, "unsolvable"),
                                                   (36, "planner_error")])
def test_fast_downwards_exit_codes_are_read_as_reasons(exit_code, reason):
    assert planner_reason(exit_code) == reason  # 232 and 247: a component killed by SIGXCPU or SIGKILL
