"""What a method returns: its answer and a typed transcript of every step it took (stored as transcripts are).

Each step is a record of its own type, told apart by `kind`. On disk a step keeps the shape
transcripts have always had, `{"kind": ..., "round": ..., "data": {...}}`, so older transcript
files load unchanged; in memory its fields are attributes.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Annotated, Any, ClassVar, Literal

from pydantic import BaseModel, Field, RootModel, model_serializer, model_validator
from pydantic_core.core_schema import SerializerFunctionWrapHandler

from csp.complexity import ComplexityReport
from csp.faults import Fault
from csp.tasks.base import Verdict


class ExecutionRecord(BaseModel):
    """The parts of a sandbox execution a trace keeps."""

    stdout: str = ""
    stderr: str = ""
    exit_code: int | None = None
    timed_out: bool = False
    killed_reason: str | None = None
    wall_s: float = 0.0

    @classmethod
    def from_execution(cls, execution: Any) -> ExecutionRecord:
        """The record of a `csp.sandbox` execution."""
        return cls(stdout=execution.stdout, stderr=execution.stderr, exit_code=execution.exit_code,
                   timed_out=execution.timed_out, killed_reason=execution.killed_reason, wall_s=execution.wall_s)

    def as_text(self, limit: int = 4000) -> str:
        """Execution output as SteerLLM reads it (stdout, then stderr and how the run ended)."""
        parts = [self.stdout[-limit:] if self.stdout else "(no output)"]
        if self.stderr.strip():
            parts.append("stderr:\n" + self.stderr[-limit:])
        if self.timed_out:
            parts.append("The program was stopped at the time limit.")
        elif self.killed_reason:
            parts.append(f"The program was killed: {self.killed_reason}.")
        elif self.exit_code:
            parts.append(f"Exit code {self.exit_code}.")
        return "\n".join(parts)


class Step(BaseModel):
    """One entry of a method's trace: which role did what in which round, with what result."""

    kind: str
    round: int = 0
    # The closed loop asks the method for a plan several times; each plan call's steps say which call they are of.
    plan_call: int | None = None

    # The name of a field whose model is the step's whole `data` (a report or a verdict stored as it is).
    _DATA_FIELD: ClassVar[str | None] = None

    @model_validator(mode="before")
    @classmethod
    def _from_stored(cls, value: Any) -> Any:
        """A stored step (`kind`, `round`, `data`) as the step's fields."""
        if not isinstance(value, dict) or "data" not in value:
            return value
        data = dict(value.get("data") or {})
        fields = {"plan_call": data.pop("plan_call", None)}
        if cls._DATA_FIELD is not None:
            fields[cls._DATA_FIELD] = data or None
        else:
            fields.update(data)
        return {"kind": value.get("kind"), "round": value.get("round", 0), **fields}

    @model_serializer(mode="wrap")
    def _to_stored(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        """The step as transcripts store it: `kind`, `round` and the rest under `data`."""
        fields = handler(self)
        kind, rnd, plan_call = fields.pop("kind"), fields.pop("round"), fields.pop("plan_call")
        if self._DATA_FIELD is not None:
            fields = fields.get(self._DATA_FIELD) or {}
        if plan_call is not None:
            fields["plan_call"] = plan_call
        return {"kind": kind, "round": rnd, "data": fields}


# Where a method's answer was taken from: its program's output when that parses as an answer, else its text.
AnswerSource = Literal["program_output", "response_text"]


class ProgramStep(Step):
    """A program the task model wrote, its run in the sandbox and the answer taken from it."""

    reasoning: str | None = None
    program: str | None = None
    no_code: bool = False
    execution: ExecutionRecord | None = None
    answer: str | None = None
    answer_source: AnswerSource | None = None


class ProgramRun(ProgramStep):
    """CSP's TaskLLM round: the guidance it was given, its program and that program's run."""

    kind: Literal["task_llm"] = "task_llm"
    guidance: str = ""


class ProgramWrite(ProgramStep):
    """Code Answer's one program and its run."""

    kind: Literal["write_program"] = "write_program"


class PlannerStep(ProgramStep):
    """One sandboxed run of a code-planning method (LLM+P, ToS, AutoToS, generalized planning): what the model
    wrote (a program, or a PDDL problem as `program`), the run, its reason code and the feedback it led to."""

    kind: Literal["planner"] = "planner"
    phase: str = ""
    reason: str | None = None
    feedback: str = ""
    instance_id: str | None = None  # the instance the run was on, when not the one evaluated (a training problem)


class CheckRun(Step):
    """One CheckLLM attempt: its checking program and that program's run on the answer, or why there was none."""

    kind: Literal["check_llm"] = "check_llm"
    attempt: int = 0
    program: str | None = None
    failure: str | None = None
    execution: ExecutionRecord | None = None


class ValidatorCheck(Step):
    """The upper-bound checker: the task's own validator's verdict on the answer."""

    kind: Literal["validator_check"] = "validator_check"
    verdict: Verdict | None = None
    _DATA_FIELD: ClassVar[str | None] = "verdict"


class ComplexityCheck(Step):
    """The Symbolic Complexity Checker's report on the round's program (none when there was no program)."""

    kind: Literal["complexity"] = "complexity"
    report: ComplexityReport | None = None
    _DATA_FIELD: ClassVar[str | None] = "report"


class SteerDecision(Step):
    """SteerLLM's decision on the round (return, terminate or continue) and its guidance."""

    kind: Literal["steer_llm"] = "steer_llm"
    decision: str = "continue"
    guidance: str | None = None


class ToolCall(Step):
    """One tool call of the Code Interpreter agent: its thought, the tool, its arguments and what it returned."""

    kind: Literal["tool_call"] = "tool_call"
    thought: str | None = None
    tool: str = ""
    args: dict[str, Any] | None = None
    observation: str = ""


class FinalAnswer(Step):
    """The Code Interpreter agent's final answer."""

    kind: Literal["final_answer"] = "final_answer"
    answer: str = ""


class DirectAnswer(Step):
    """Only Question's one answer."""

    kind: Literal["answer"] = "answer"
    answer: str = ""


class StepChoice(Step):
    """One SayCan decision: every candidate with its likelihood, feasibility and score, and the one chosen."""

    kind: Literal["saycan"] = "saycan"
    candidates: list[str] = Field(default_factory=list)
    likelihood: list[float] = Field(default_factory=list)
    likelihood_source: str = "ranking"
    feasibility: list[float] = Field(default_factory=list)
    scores: list[float] = Field(default_factory=list)
    chosen: str | None = None


class StepProposal(Step):
    """One HMAS-2 planner proposal, the feedback it was given and what was wrong with it (None: it passed)."""

    kind: Literal["hmas2_propose"] = "hmas2_propose"
    attempt: int = 0
    feedback: str = ""
    proposed: list[str] = Field(default_factory=list)
    problem: str | None = None


class StepReview(Step):
    """One HMAS-2 robot's review of a proposed step."""

    kind: Literal["hmas2_review"] = "hmas2_review"
    robot: str = ""
    reply: str = ""
    agrees: bool = False


class FaultStep(Step):
    """The fault that ended the method: the last step of a transcript whose method did not finish."""

    kind: Literal["fault"] = "fault"
    fault: Fault | None = None
    _DATA_FIELD: ClassVar[str | None] = "fault"


AnyStep = Annotated[ProgramRun | ProgramWrite | PlannerStep | CheckRun | ValidatorCheck | ComplexityCheck | SteerDecision | ToolCall
                    | FinalAnswer | DirectAnswer | StepChoice | StepProposal | StepReview | FaultStep,
                    Field(discriminator="kind")]

# The transcripts a method call has opened so far, while an evaluation records them (see `recording`).
_OPEN_TRANSCRIPTS: ContextVar[list[Transcript] | None] = ContextVar("open_transcripts", default=None)


@contextmanager
def recording() -> Iterator[list[Transcript]]:
    """Collect every transcript a method opens inside the block, so a fault raised deep in its loop
    cannot take the steps already done with it (the list holds them in the order they were opened)."""
    opened: list[Transcript] = []
    token = _OPEN_TRANSCRIPTS.set(opened)
    try:
        yield opened
    finally:
        _OPEN_TRANSCRIPTS.reset(token)


class Transcript(RootModel[list[AnyStep]]):
    """Every step of one method call (or of every plan call of a closed-loop trial), in order."""

    root: list[AnyStep] = Field(default_factory=list)

    def model_post_init(self, context: Any, /) -> None:
        opened = _OPEN_TRANSCRIPTS.get()
        if opened is not None:
            opened.append(self)

    # Iterating a transcript gives its steps, where BaseModel's iteration gives (field, value) pairs.
    def __iter__(self) -> Iterator[AnyStep]:  # type: ignore[override]  # steps, not BaseModel's pairs
        """The steps, in order."""
        return iter(self.root)

    def __len__(self) -> int:
        """How many steps."""
        return len(self.root)

    def __getitem__(self, index: int) -> AnyStep:
        """The step at `index`."""
        return self.root[index]

    def append(self, step: AnyStep) -> None:
        """Record one more step."""
        self.root.append(step)

    def dump(self) -> list[dict[str, Any]]:
        """The steps as transcript files store them."""
        return [step.model_dump(mode="json") for step in self.root]

    def answer_rounds(self) -> list[ProgramStep]:
        """The steps whose program gave the method its answer, in round order."""
        return [step for step in self.root if isinstance(step, ProgramStep) and step.answer_source is not None]

    def sandbox_seconds(self) -> float:
        """Wall seconds the sandbox spent on the programs of these steps."""
        return sum(step.execution.wall_s for step in self.root
                   if isinstance(step, ProgramStep | CheckRun) and step.execution is not None)


class MethodResult(BaseModel):
    """What every method returns, so results, transcripts and reports need no special cases."""

    answer: str
    response_text: str = ""
    program_output: str | None = None
    rounds: int = 1
    stop_reason: str = "answered"
    trace: Transcript = Field(default_factory=Transcript)
    extra: dict[str, Any] = Field(default_factory=dict)

    def candidate_answers(self) -> list[str]:
        """Every answer text (final answer, program output, response), for `paper` on tasks without a released evaluation."""
        seen: list[str] = []
        for text in (self.answer, self.program_output, self.response_text):
            if text and text not in seen:
                seen.append(text)
        return seen

    @classmethod
    def partial(cls, opened: list[Transcript], fault: Fault) -> MethodResult:
        """What a method had done when `fault` stopped it: every step recorded so far, then the fault.

        `opened` are the transcripts the method call opened (csp.methods.result.recording); a closed-loop
        trial opens one per plan call. The answer is the last one taken from a program, if any."""
        steps: list[AnyStep] = []
        seen: set[int] = set()
        for transcript in opened:
            for step in transcript:
                if id(step) not in seen:  # a combined transcript repeats the steps of those it was built from
                    seen.add(id(step))
                    steps.append(step)
        trace = Transcript(steps)
        answered = trace.answer_rounds()
        last = answered[-1] if answered else None
        rounds = len({(s.plan_call, s.round) for s in steps if isinstance(s, ProgramStep)})
        trace.append(FaultStep(round=last.round if last else 0, fault=fault))
        return cls(answer=last.answer or "" if last else "", response_text=(last.reasoning or "") if last else "",
                   program_output=last.execution.stdout if last and last.execution else None, trace=trace,
                   rounds=rounds, stop_reason=f"fault:{fault.reason}")

    @classmethod
    def from_plan_calls(cls, plans: list[MethodResult], *, stop_reason: str, extra: dict[str, Any]) -> MethodResult:
        """One result of a closed-loop trial: the last plan's answer, every plan call's steps tagged with its call."""
        last = plans[-1] if plans else None
        steps = [step.model_copy(update={"plan_call": i}) for i, plan in enumerate(plans) for step in plan.trace]
        return cls(answer=last.answer if last else "", response_text=last.response_text if last else "",
                   program_output=last.program_output if last else None, trace=Transcript(steps),
                   rounds=sum(plan.rounds for plan in plans), stop_reason=stop_reason, extra=extra)
