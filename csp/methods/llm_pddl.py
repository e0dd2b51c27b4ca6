"""LLM+P (Liu et al. 2023): the model writes the PDDL problem of a natural-language question, given the domain and
one worked example; a classical planner solves it; the plan is mapped back to the task's answer.

The domain and the problem's mapping back are the task's PDDL encoding (csp.tasks.pddl.encoding: a PDDL family's
own domain, or the faithful encoding a native family ships). The worked example is the first problem of the
task's `train` split, as question and PDDL problem. The planner is Fast Downward (up_fast_downward's build,
shown read-only inside the sandbox; `search` is its search, A* with LM-cut by default), run with the model's
PDDL in the sandbox under the same limits as CSP programs. Reason codes: `goal` (the mapped plan is valid),
`no_problem` (the reply holds no `(define`), `pddl_parse_error` (the planner's translator or search refused
the PDDL; its message is kept), `pddl_unsupported` (it parses, but uses what the planner's search does not support), `unsolvable` (the planner proved the problem has no plan, or its search is
incomplete and found none), `planner_limit` (time or memory), `planner_error`, `wrong_encoding` (the plan
does not map back to the task's answer, or maps to an answer the task rejects: valid in the model's PDDL,
invalid in the task; this label is read from the task's verdict after the method's work is done and changes
nothing it does).
"""

from __future__ import annotations

import functools
import importlib.util
import json
from pathlib import Path
from typing import Any, ClassVar

import dspy
from pydantic import BaseModel

from csp import sandbox
from csp.methods import fd_driver, planning
from csp.methods.registry import register_method
from csp.methods.result import ExecutionRecord, MethodResult, PlannerStep, Transcript
from csp.planner_signatures import WritePddlProblem
from csp.provenance import Role
from csp.tasks.base import Instance, Task
from csp.tasks.offers import EncodingError
from csp.tasks.pddl.answer import read_action
from csp.tasks.pddl.encoding import encoding_of

# Fast Downward's driver exit codes (driver/returncodes.py) by the reason they are.
_REASONS = {10: "unsolvable", 11: "unsolvable", 12: "unsolvable", 20: "planner_limit", 21: "planner_limit",
            22: "planner_limit", 23: "planner_limit", 24: "planner_limit", 30: "pddl_parse_error",
            31: "pddl_parse_error", 33: "pddl_parse_error", 34: "pddl_unsupported"}


def planner_reason(exit_code: int) -> str:
    """The reason code of Fast Downward's exit code; a component it stopped at its CPU limit (SIGXCPU) or killed
    (SIGKILL) exits with 256 minus the signal."""
    if exit_code > 128 and 256 - exit_code in (9, 24):
        return "planner_limit"
    return _REASONS.get(exit_code, "planner_error")


class PlannerOutcome(BaseModel):
    """What the sandboxed planner printed: its exit code, its log's tail and the plan it wrote."""

    exit_code: int
    log: str = ""
    plan: str | None = None


@functools.cache
def planner_dir() -> Path | None:
    """Fast Downward's folder in the installed up_fast_downward package (None when it is not installed)."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or spec.origin is None:
        return None
    folder = Path(spec.origin).parent / "downward"
    return folder if (folder / "fast-downward.py").is_file() else None


@functools.cache
def worked_example(task: Task[Any, Any]) -> tuple[str, str]:
    """The first problem of the task's train split: its question and its PDDL problem."""
    from csp.tasks.store import training_problems

    encoding = encoding_of(task)
    assert encoding is not None
    example = training_problems(task.name, 1)[0]
    return task.prompt(example), encoding.problem(example)


def problem_text(reply: str) -> str | None:
    """The PDDL problem of a reply: from its first `(define` to its end, fences dropped."""
    start = reply.lower().find("(define")
    if start < 0:
        return None
    return reply[start:].replace("```", "").strip() + "\n"


def planner_message(log: str) -> str:
    """The planner's own words on what it refused: its log without the driver's bookkeeping lines, last lines first kept."""
    bookkeeping = ("INFO", "[t=", "Driver", "translate exit code", "search exit code", "Remove intermediate")
    lines = [ln.strip() for ln in log.splitlines() if ln.strip() and not ln.startswith(bookkeeping)]
    return "\n".join(lines[-8:])[:1500]


@register_method("llm_pddl")
class LlmPlusP(dspy.Module):
    """One WritePddlProblem call (served by the task model), then Fast Downward on the problem in the sandbox."""

    ROLES: ClassVar[dict[str, Role]] = {"write": "task"}
    PLAIN_ONLY: ClassVar[str] = ("its domain and worked example are in the plain vocabulary, where a variant renames each instance's words apart")

    def __init__(self, task: Task, *, search: str = "astar(lmcut())", planner_s: float = 40.0,
                 timeout_s: float = 50.0, memory_mb: int = 4096):
        super().__init__()
        self.task = task
        self.search = search
        self.planner_s = planner_s
        self.timeout_s = timeout_s
        self.memory_mb = memory_mb
        self.write = dspy.Predict(WritePddlProblem)

    @classmethod
    def refusal(cls, task: Task) -> str | None:
        """Why the method cannot run on `task` (None: it can)."""
        from csp.tasks.store import load_spec

        if encoding_of(task) is None:
            return f"llm_pddl needs a PDDL encoding of the task; {task.name} ships none (see its README)"
        if "train" not in load_spec(task.name).splits:
            return f"llm_pddl takes its worked example from the train split, which {task.name} does not have"
        if planner_dir() is None:
            return "llm_pddl needs Fast Downward, from the up_fast_downward package, which is not installed"
        return None

    def plan(self, pddl: str) -> tuple[ExecutionRecord, PlannerOutcome | None]:
        """Fast Downward on the encoding's domain and `pddl`, in the sandbox with its folder read-only."""
        encoding = encoding_of(self.task)
        assert encoding is not None
        folder = planner_dir()
        config = sandbox.SandboxConfig(timeout_s=self.timeout_s, memory_mb=self.memory_mb,
                                       readonly_paths=[folder] if folder else [])
        files = {"domain.pddl": encoding.domain(), "problem.pddl": pddl,
                 # The planner's own limit stays under the sandbox's CPU limit, which its driver refuses to exceed.
                 "search.json": json.dumps({"search": self.search,
                                            "time_s": max(1.0, min(self.planner_s, config.cpu_limit() - 1))})}
        execution = ExecutionRecord.from_execution(sandbox.run(Path(fd_driver.__file__).read_text(), files=files,
                                                               config=config))
        for line in reversed(execution.stdout.splitlines()):
            if line.startswith(fd_driver.MARK):
                return execution, PlannerOutcome.model_validate_json(line[len(fd_driver.MARK):])
        return execution, None

    def forward(self, question: str, problem: Instance | None = None, **_: object) -> MethodResult:
        if problem is None:
            raise ValueError("llm_pddl needs the instance (problem=...) to map its plan back")
        encoding = encoding_of(self.task)
        assert encoding is not None
        example_question, example_problem = worked_example(getattr(self.task, "task", self.task))
        written = self.write(domain=encoding.domain(), example_question=example_question,
                             example_problem=example_problem, question=question)
        pddl = problem_text(written.problem_pddl or "")
        trace = Transcript()
        step = PlannerStep(phase="planner", program=pddl, no_code=pddl is None)
        trace.append(step)
        answer, extra = "", {}
        if pddl is None:
            step.reason = "no_problem"
        else:
            step.execution, outcome = self.plan(pddl)
            if outcome is None:
                step.reason = "planner_limit" if planning.killed_reason(step.execution) else "planner_error"
            elif outcome.plan is None:
                step.reason = planner_reason(outcome.exit_code)
                step.feedback = planner_message(outcome.log)
                extra["planner_message"] = step.feedback
            else:
                actions = [a for a in map(read_action, outcome.plan.splitlines()) if a is not None]
                try:
                    answer = encoding.answer(problem, actions)
                except EncodingError as exc:
                    step.reason, step.feedback = "wrong_encoding", str(exc)
                else:
                    step.answer = answer  # mapped back by csp from the planner's plan
                    valid = self.task.check(problem, answer).valid
                    step.reason = "goal" if valid else "wrong_encoding"
        return planning.result(answer, trace, stop_reason=step.reason or "planner_error", extra=extra)
