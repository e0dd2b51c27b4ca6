"""What the code-planning methods (LLM+P, Thought of Search, AutoToS, generalized planning) share: the
refusal of a task they do not apply to, their trace step, and the harness's reading of what csp's
generic search (csp.methods.search) printed in the sandbox."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any, Literal, TypeVar

from pydantic import BaseModel, ValidationError

from csp import sandbox
from csp.episode import by_text, try_step
from csp.errors import UsageError
from csp.methods import search as search_module
from csp.methods.result import ExecutionRecord, MethodResult, PlannerStep, Transcript
from csp.tasks.base import Action, Instance, StepwiseTask, Task

SEARCH_FILE = "csp_search.py"


class MethodDoesNotApply(UsageError):
    """A method asked to run on a task lacking what it needs (a PDDL encoding, the step-wise protocol, a train split)."""


def discrete_stepwise_refusal(method: str, task: Task) -> str | None:
    """Why `method`, which searches the task's step-wise protocol action by action, cannot run on `task` (None: it can)."""
    if not isinstance(task, StepwiseTask):
        return f"{method} needs the step-wise protocol, which {task.name} does not have"
    if task.motion:
        return (f"{method} needs a finite set of actions per state; {task.name}'s step-wise actions are a skill library "
                "sampled from continuous motions, which a successor function cannot enumerate")
    return None


def method_refusal(config: dict[str, Any], task_name: str, variant: str = "plain") -> str | None:
    """Why the method a config names cannot run on the task under the variant (None: it can), before anything is built.

    A method declares what it needs of a task with `refusal(task)`; one written for the plain vocabulary
    says why in `PLAIN_ONLY`."""
    from csp.methods.registry import method_class
    from csp.tasks.base import get_task

    kind = str(config.get("kind") or config["name"])
    cls = method_class(kind)
    refusal = getattr(cls, "refusal", None)
    reason = refusal(get_task(task_name)) if refusal is not None else None
    plain_only = getattr(cls, "PLAIN_ONLY", None)
    if not reason and variant != "plain" and plain_only:
        reason = f"{kind} runs with the plain prompt only: {plain_only}"
    return reason


def scene(problem: Instance) -> Instance:
    """The instance to plan from: a closed loop's scene as it is now (csp.context), else the instance evaluated."""
    from csp.context import current_instance

    return current_instance() or problem


class SearchOutcome(BaseModel):
    """What csp's search printed: how it ended, the plan it found (steps of action texts) and nodes expanded."""

    status: Literal["found", "exhausted", "node_limit", "time_limit", "error"]
    plan: list[list[str]] | None = None
    expanded: int = 0
    error: str | None = None


class Visit(BaseModel):
    """One state of AutoToS's probe walk: the model's goal test there and the steps its successor function offered."""

    goal: bool
    steps: list[list[str]]


class ProbeOutcome(BaseModel):
    """What AutoToS's probe printed: the states it visited, and the generic check that failed, if any."""

    status: Literal["probed", "error"]
    visits: list[Visit] = []
    error: str | None = None


OutcomeT = TypeVar("OutcomeT", bound=BaseModel)


def read_outcome(stdout: str, model: type[OutcomeT]) -> OutcomeT | None:
    """The last outcome line csp's search printed, or None (the program died before printing one)."""
    for line in reversed(stdout.splitlines()):
        if line.startswith(search_module.MARK):
            try:
                return model.model_validate_json(line[len(search_module.MARK):])
            except ValidationError:
                return None
    return None


@functools.cache
def search_source() -> str:
    """csp's generic search as the sandbox receives it."""
    return Path(search_module.__file__).read_text()


def run_with_search(code: str, call: str, config: sandbox.SandboxConfig) -> ExecutionRecord:
    """The model's `code`, then `call` of csp's search module on its globals, in one sandbox run."""
    program = f"{code}\n\nimport csp_search as _csp_search\n_csp_search.{call}\n"
    return ExecutionRecord.from_execution(sandbox.run(program, files={SEARCH_FILE: search_source()}, config=config))


def killed_reason(execution: ExecutionRecord) -> str | None:
    """The reason code of a sandbox run stopped by a limit (None: it ran to its end)."""
    if execution.timed_out or execution.killed_reason == "timeout":
        return "time_limit"
    if execution.killed_reason:
        return f"sandbox_{execution.killed_reason.split(':')[0]}"
    return None


class Replay(BaseModel):
    """A plan of action texts replayed through the task's step-wise simulator."""

    model_config = {"arbitrary_types_allowed": True}

    steps: list[list[Action]]
    state: Any
    illegal: str | None = None  # why the first illegal step is illegal, naming it


def replay_texts(task: StepwiseTask[Any], instance: Instance, plan: list[list[str]]) -> Replay:
    """`plan` executed step by step; it stops at the first step the simulator rejects."""
    state = task.initial_state(instance)
    done: list[list[Action]] = []
    for k, texts in enumerate(plan, 1):
        legal = by_text(task.legal_actions(instance, state))
        unknown = [t for t in texts if t not in legal]
        if unknown:
            return Replay(steps=done, state=state, illegal=f"step {k}: {unknown[0]!r} is not a legal action there")
        after, error = try_step(task, instance, state, [legal[t] for t in texts])
        if error is not None:
            return Replay(steps=done, state=state, illegal=f"step {k}: {error.code}: {error.message}")
        done.append([legal[t] for t in texts])
        state = after
    return Replay(steps=done, state=state)


def action_examples(task: StepwiseTask[Any], instance: Instance, limit: int = 6) -> str:
    """The step-wise protocol's action syntax, shown by the legal actions of the initial state (never a plan)."""
    texts = [a.text for a in task.legal_actions(instance, task.initial_state(instance))][:limit]
    return "\n".join(texts) or "(no action is legal in the initial state)"


def result(answer: str, trace: Transcript, *, stop_reason: str, rounds: int = 1, extra: dict[str, Any] | None = None,
           program_output: str | None = None) -> MethodResult:
    """A code-planning method's result: its answer, trace and reason code.

    `program_output` is what a released evaluation reads as the program's output (csp.published.paper): the
    program's own stdout where it prints the answer (genplan); where csp assembles the answer from a search's
    or a planner's plan, the answer itself (the default), since their stdout is csp's outcome line."""
    last = next((s for s in reversed(trace.root) if isinstance(s, PlannerStep)), None)
    return MethodResult(answer=answer, response_text=(last.reasoning or "") if last else "",
                        program_output=program_output if program_output is not None else (answer or None),
                        trace=trace, rounds=rounds, stop_reason=stop_reason, extra=extra or {})
