"""AutoToS (Cao et al. 2024): Thought of Search with automatic feedback from unit tests of the model's successor
function and goal test, over several rounds.

Where the test transitions come from: the task's step-wise simulator (`legal_actions`, `apply_step`,
`is_goal`) on states reached from the initial state by legal steps, never the reference solver, a
stored plan or a bound. Each round, a probe run in the sandbox (csp.methods.search.probe) walks the
model's own space from its initial state by the first step offered, up to `probe_depth` steps, and
prints the goal test and the offered steps at each state; the harness replays the walk in the
simulator and checks, state by state:

* generic checks (in the sandbox): `is_goal` returns a bool, `successors` yields `(step, state)`
  pairs with hashable states and leaves its input unchanged (`program_error`);
* the goal test: false on every non-goal state of the walk, true on a goal state (`wrong_goal_test`);
* soundness: every offered step is legal in the simulator (`unsound_successors`);
* completeness: every legal action of the simulator appears in an offered step (`incomplete_successors`).

The first failure is fed back and the model rewrites its functions. Once the probe passes, csp's
search runs (as in csp.methods.tos); a plan that is illegal, misses the goal, or a search that fails
is fed back too. Stop at `goal` or after `max_rounds` rounds with the last round's reason code.
"""

from __future__ import annotations

from typing import Any, ClassVar

from csp.episode import by_text, try_step
from csp.methods import planning
from csp.methods.base import extract_code
from csp.methods.registry import register_method
from csp.methods.result import MethodResult, PlannerStep, Transcript
from csp.methods.tos import ThoughtOfSearch, search_plan
from csp.tasks.base import Instance, StepwiseTask, Task

TEST_SOURCE = "step-wise simulator on states reached from the initial state"


def check_walk(task: StepwiseTask[Any], instance: Instance, visits: list[planning.Visit]) -> tuple[str, str] | None:
    """The first disagreement between the model's probe walk and the simulator: (reason code, feedback)."""
    state = task.initial_state(instance)
    path: list[list[str]] = []
    for visit in visits:
        where = "the initial state" if not path else "the state after " + " ; ".join(" | ".join(s) for s in path)
        goal = task.is_goal(instance, state)
        if visit.goal != goal:
            return "wrong_goal_test", f"is_goal returned {visit.goal} on {where}, which is {'' if goal else 'not '}a goal state."
        if goal:
            break  # the search stops at a goal: what it offers beyond is never used
        legal = by_text(task.legal_actions(instance, state))
        for texts in visit.steps:
            unknown = [t for t in texts if t not in legal]
            if unknown:
                return "unsound_successors", f"successors offers {unknown[0]!r} in {where}, where it is not a legal action."
            _after, error = try_step(task, instance, state, [legal[t] for t in texts])
            if error is not None:
                return "unsound_successors", f"successors offers the step {texts} in {where}: {error.message}."
        offered = {t for texts in visit.steps for t in texts}
        missing = [t for t in legal if t not in offered]
        if missing:
            return ("incomplete_successors",
                    f"successors misses the legal action {missing[0]!r} in {where} ({len(missing)} legal actions missing).")
        if not visit.steps:
            break
        state = task.apply_step(instance, state, [legal[t] for t in visit.steps[0]])
        path.append(visit.steps[0])
    return None


@register_method("autotos")
class AutoToS(ThoughtOfSearch):
    """Rounds of WriteSearchFunctions (served by the task model), each tested against the simulator before the search."""

    KIND: ClassVar[str] = "autotos"
    TEST_TRANSITIONS: ClassVar[str] = TEST_SOURCE  # where AutoToS's soundness and completeness tests come from

    def __init__(self, task: Task, *, max_rounds: int = 5, probe_depth: int = 4, max_nodes: int = 200_000,
                 search_s: float = 40.0, timeout_s: float = 50.0, memory_mb: int = 4096):
        super().__init__(task, max_nodes=max_nodes, search_s=search_s, timeout_s=timeout_s, memory_mb=memory_mb)
        if max_rounds < 1 or probe_depth < 0:
            raise ValueError("max_rounds must be at least 1 and probe_depth at least 0")
        self.max_rounds = max_rounds
        self.probe_depth = probe_depth

    def _probe(self, instance: Instance, code: str, trace: Transcript, round_no: int,
               reasoning: str | None) -> tuple[str, str] | None:
        """The unit tests of one round: the sandboxed probe, then its walk against the simulator."""
        step = PlannerStep(round=round_no, phase="unit_tests", reasoning=reasoning, program=code)
        trace.append(step)
        step.execution = planning.run_with_search(code, f"probe(globals(), {self.probe_depth})", self.limits.config)
        outcome = planning.read_outcome(step.execution.stdout, planning.ProbeOutcome)
        failure: tuple[str, str] | None
        if outcome is None:
            reason = planning.killed_reason(step.execution) or "program_error"
            failure = reason, f"The unit tests could not run your functions ({reason}):\n{step.execution.as_text(1500)}"
        elif outcome.status == "error":
            failure = "program_error", f"A generic check failed: {outcome.error}"
        else:
            failure = check_walk(self.task, instance, outcome.visits)  # type: ignore[arg-type]  # refused unless step-wise
        if failure is not None:
            step.reason, step.feedback = failure
        return failure

    def forward(self, question: str, problem: Instance | None = None, **_: object) -> MethodResult:
        problem, trace, syntax = self._start(problem)
        feedback, reason, answer = "", "no_code", None
        for round_no in range(self.max_rounds):
            written = self.write(question=question, action_syntax=syntax, feedback=feedback)
            code = extract_code(written.program) or extract_code(written.reasoning)
            failure = None if code is None else self._probe(problem, code, trace, round_no, written.reasoning)
            if failure is not None:
                reason, feedback = failure
                continue
            answer, reason, feedback = search_plan(self.task, problem, code, self.limits, trace, round_no=round_no,
                                                   reasoning=written.reasoning)
            if answer is not None:
                return planning.result(answer, trace, stop_reason=reason, rounds=round_no + 1,
                                       extra={"test_transitions": TEST_SOURCE})
        return planning.result("", trace, stop_reason=reason, rounds=self.max_rounds,
                               extra={"test_transitions": TEST_SOURCE})
