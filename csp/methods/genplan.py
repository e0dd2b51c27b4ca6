"""Generalized planning (Silver et al., AAAI 2024): from the domain and two training problems the model writes one
program that solves any problem of the family; it is debugged on the training problems and then runs on every
test instance with no further model call.

The training problems are the first two of the task's `train` split (generated, distinct from the test
instances up to renaming). The program reads one question on standard input and prints its answer. Each
round it runs in the sandbox on both training problems; the first failure is fed back, of four kinds as in the
paper: an exception (its traceback), a timeout, plan syntax (the answer does not parse) and plan semantics
(the task's validator on the training problem: the paper's VAL feedback, never on a test instance). After
`max_rounds` rounds the last program is kept even if it still fails on train.

The program is written once per run: the first instance evaluated writes it (its LM calls are that
instance's), every other instance of the run reuses it with no call, so the family's cost is paid once
and a report's cost per solved instance is the amortised one. A run spread over worker processes writes
it once per worker; a resumed run writes it again at its first new instance, from DSPy's response cache
when that is on (the default), so at no new cost. Reason codes per test instance: `answered`,
`wrong_plan` (the answer the task rejects; read from the task's verdict after the method's work is done,
changing nothing it does), `program_error`, `time_limit`, `sandbox_<limit>`, `no_answer` (nothing
parseable printed), `no_program` (no round wrote code).
"""

from __future__ import annotations

import threading
from typing import Any, ClassVar

import dspy
from pydantic import BaseModel

from csp import sandbox
from csp.methods import planning
from csp.methods.base import extract_code, parse_safely, short
from csp.methods.registry import register_method
from csp.methods.result import ExecutionRecord, MethodResult, PlannerStep, Transcript
from csp.planner_signatures import WriteGeneralPlanner
from csp.provenance import Role
from csp.tasks.base import ClosedLoopTask, Instance, ParseError, Task
from csp.tasks.store import training_problems


class GeneralProgram(BaseModel):
    """The program written for the family and the trace of its writing (steps on the training problems)."""

    code: str | None
    trace: Transcript
    rounds: int


class SharedProgram:
    """The run's one general program, written once by the first instance; copies of the method share it."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.program: GeneralProgram | None = None

    def __deepcopy__(self, memo: dict[int, Any]) -> SharedProgram:
        return self  # the evaluator copies the method per instance: the program is the run's, not the copy's


def domain_text(task: Task[Any, Any]) -> str:
    """The domain as the model is shown it: the PDDL domain when the task has an encoding, else the rules of its questions."""
    from csp.tasks.pddl.encoding import encoding_of

    encoding = encoding_of(task)
    if encoding is not None:
        return encoding.domain()
    return f"The {task.name} domain: its rules and answer format are stated in full in every question."


@register_method("genplan")
class GeneralizedPlanning(dspy.Module):
    """Rounds of WriteGeneralPlanner (served by the task model) debugged on train, then the program on each instance."""

    ROLES: ClassVar[dict[str, Role]] = {"write": "task"}
    PLAIN_ONLY: ClassVar[str] = ("its one program for the family is written from training problems in the plain vocabulary, where a variant renames each instance's words apart")

    def __init__(self, task: Task, *, max_rounds: int = 5, timeout_s: float = 50.0, memory_mb: int = 4096):
        super().__init__()
        if max_rounds < 1:
            raise ValueError("max_rounds must be at least 1")
        self.task = task
        self.max_rounds = max_rounds
        self.config = sandbox.SandboxConfig(timeout_s=timeout_s, memory_mb=memory_mb)
        self.shared = SharedProgram()
        self.write = dspy.Predict(WriteGeneralPlanner)

    @classmethod
    def refusal(cls, task: Task) -> str | None:
        """Why the method cannot run on `task` (None: it can)."""
        from csp.tasks.store import load_spec

        if task.motion:
            return f"genplan needs a discrete task; {task.name}'s plans are continuous motions"
        if isinstance(task, ClosedLoopTask):
            return (f"genplan runs its one program on each test instance as given; {task.name} is evaluated in a closed "
                    "loop that re-plans from perceived scenes mid-trial")
        if "train" not in load_spec(task.name).splits:
            return f"genplan needs the task's train split, which {task.name} does not have"
        return None

    def run_on(self, code: str, question: str, step: PlannerStep) -> tuple[str | None, str]:
        """The program on one question: (its answer when it printed one that parses, the reason code)."""
        step.execution = ExecutionRecord.from_execution(sandbox.run(code, stdin=question, config=self.config))
        killed = planning.killed_reason(step.execution)
        if killed:
            return None, killed
        if step.execution.exit_code:
            return None, "program_error"
        answer = step.execution.stdout
        if isinstance(parse_safely(self.task, answer), ParseError):
            return None, "no_answer"
        step.answer = answer
        return answer, "answered"

    def _train_feedback(self, code: str, problems: list[Instance], trace: Transcript, round_no: int,
                        reasoning: str | None) -> str:
        """The program on each training problem; the first failure's feedback ('' when it solves both)."""
        for problem in problems:
            step = PlannerStep(round=round_no, phase="train", reasoning=reasoning, program=code, instance_id=problem.id)
            trace.append(step)
            answer, reason = self.run_on(code, self.task.prompt(problem), step)
            assert step.execution is not None
            if reason == "program_error":
                step.feedback = f"On training problem {problem.id} the program raised:\n{short(step.execution.stderr, 1500)}"
            elif reason == "no_answer":
                printed = short(step.execution.stdout, 600) or "(nothing)"
                step.feedback = (f"On training problem {problem.id} the program printed no answer in the format the "
                                 f"question asks for; it printed:\n{printed}")
            elif reason != "answered":
                step.feedback = f"On training problem {problem.id} the program was stopped ({reason})."
            else:
                parsed = parse_safely(self.task, answer or "")
                verdict = self.task.check(problem, answer or "")
                if isinstance(parsed, ParseError) or not verdict.valid:
                    reason = "wrong_plan"
                    step.feedback = f"On training problem {problem.id} the plan is invalid: {verdict.code}: {verdict.message}"
            step.reason = reason
            if step.feedback:
                return step.feedback
        return ""

    def general_program(self) -> GeneralProgram:
        """Write and debug the family's program on the training problems."""
        problems = training_problems(self.task.name)
        shown = "\n\n".join(f"Training problem {k + 1}:\n{self.task.prompt(p)}" for k, p in enumerate(problems))
        trace, feedback, code = Transcript(), "", None
        for round_no in range(self.max_rounds):
            written = self.write(domain=domain_text(self.task), training_problems=shown, feedback=feedback)
            code = extract_code(written.program) or extract_code(written.reasoning) or code
            if code is None:
                feedback = "The reply held no Python program in a ```python block."
                continue
            feedback = self._train_feedback(code, problems, trace, round_no, written.reasoning)
            if not feedback:
                return GeneralProgram(code=code, trace=trace, rounds=round_no + 1)
        return GeneralProgram(code=code, trace=trace, rounds=self.max_rounds)

    def forward(self, question: str, problem: Instance | None = None, **_: object) -> MethodResult:
        if problem is None:
            raise ValueError("genplan needs the instance (problem=...)")
        with self.shared.lock:
            wrote_it = self.shared.program is None
            if wrote_it:
                self.shared.program = self.general_program()
            general = self.shared.program
        assert general is not None
        # Only the instance that wrote the program carries its writing (and its LM calls).
        trace = Transcript(list(general.trace) if wrote_it else [])
        extra = {"general_program": "written here" if wrote_it else "shared", "train_rounds": general.rounds}
        if general.code is None:
            return planning.result("", trace, stop_reason="no_program", extra=extra)
        step = PlannerStep(phase="test", program=general.code, instance_id=problem.id)
        trace.append(step)
        answer, reason = self.run_on(general.code, question, step)
        if answer is not None:
            step.answer_source = "program_output"  # the test run's answer, never a training problem's
        if answer is not None and not self.task.check(problem, answer).valid:
            reason = "wrong_plan"
        step.reason = reason
        return planning.result(answer or "", trace, stop_reason=reason, rounds=general.rounds if wrote_it else 0,
                               extra=extra, program_output=step.execution.stdout if step.execution else None)
