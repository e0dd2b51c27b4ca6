"""Code-as-Symbolic-Planner: TaskLLM writes a planning program, CheckLLM checks, SteerLLM steers.

Each round: TaskLLM writes a program (round 0 always asks for code); the sandbox runs it; the
answer is the program's output if it parses, else TaskLLM's response text; CheckLLM writes a
checking program that runs in the sandbox on that answer (asked again, up to
`checker_attempts`, when it gives no code or its program crashes); the Symbolic Complexity
Checker scores the program; SteerLLM reads the round report and decides to return the answer,
terminate, or continue with guidance. The execution output reaches TaskLLM only through the
guidance. In the last round nothing can change the outcome, so the answer is accepted without
checking or steering (with `max_rounds=1` this is exactly the Code Answer baseline plus the
sandbox).

`history` is how each role sees earlier rounds. `append` (the default): each role holds one conversation
per instance, and every round's request is the previous round's request followed by the role's reply
(programs clipped as below) and the new round's material, so the previous request is a byte-identical
prefix a provider's prompt cache serves; the question is sent once, in the first turn. `latest`: each
request stands alone, TaskLLM reading earlier rounds as a clipped summary (`prior_rounds`), CheckLLM
and SteerLLM this round only.

`checker="validator"` is an upper-bound variant, never the method itself: SteerLLM is given the
task's own validator verdict in place of CheckLLM's (it needs the instance, so it only runs
where the runner passes `problem`).
"""

from __future__ import annotations

import logging
from contextlib import nullcontext
from contextvars import ContextVar
from typing import Any, ClassVar, Literal

import dspy

from csp import sandbox
from csp.complexity import ScorerName, score_program
from csp.lm.cache import extended_conversation
from csp.methods.base import answer_from, extract_code, short
from csp.methods.registry import register_method
from csp.methods.result import (
    CheckRun,
    ComplexityCheck,
    ExecutionRecord,
    MethodResult,
    ProgramRun,
    SteerDecision,
    Transcript,
    ValidatorCheck,
)
from csp.provenance import Role
from csp.signatures import Steer, WriteChecker, WritePlanner
from csp.tasks.base import Instance, Task

NO_CHECKER = "no checker"
HistoryLayout = Literal["append", "latest"]
PROGRAM_CLIP, NOTE_CLIP = 1200, 600  # characters of an earlier round's program and of its reasoning or guidance


_CONVERSING: ContextVar[bool] = ContextVar("csp_conversing", default=False)


class _AskedInConversation(logging.Filter):
    """Drops DSPy's missing-input warning for a conversation's turns: each asks only what its round adds."""

    def filter(self, record: logging.LogRecord) -> bool:
        return not (_CONVERSING.get() and record.getMessage().startswith("Not all input fields were provided"))


logging.getLogger("dspy.predict.predict").addFilter(_AskedInConversation())


class Conversation:
    """One role's requests on one instance: standing alone (`latest`), or one conversation that each call extends."""

    def __init__(self, predictor: dspy.Predict, layout: HistoryLayout):
        self.predictor, self.layout = predictor, layout
        self.turns: list[dict[str, Any]] = []
        self._asked: dict[str, Any] = {}

    def ask(self, question: str, *, last: bool = False, **inputs: Any) -> Any:
        """The role's reply to this round's inputs (the question goes in a conversation's first turn only);
        `last`: no later round extends this call, so nothing is written to the cache for one."""
        if self.layout == "latest":
            return self.predictor(question=question, conversation=dspy.History(messages=[]), **inputs)
        self._asked = inputs if self.turns else {"question": question, **inputs}
        token = _CONVERSING.set(True)
        try:
            with extended_conversation() if not last else nullcontext():
                return self.predictor(conversation=dspy.History(messages=list(self.turns)), **self._asked)
        finally:
            _CONVERSING.reset(token)

    def keep(self, **reply: Any) -> None:
        """The reply the next call shows as this call's (appended after what this call asked)."""
        if self.layout == "append":
            self.turns.append({**self._asked, **reply})


@register_method("csp")
class CodeAsSymbolicPlanner(dspy.Module):
    """The multi-round CSP loop as a DSPy module: TaskLLM, CheckLLM and SteerLLM, each its own model role."""

    ROLES: ClassVar[dict[str, Role]] = {"task_llm": "task", "check_llm": "check", "steer_llm": "steer"}

    def __init__(self, task: Task, *, max_rounds: int = 3, use_checker: bool = True, use_complexity: bool = True,
                 scorer: ScorerName = "ast", timeout_s: float = 50.0, checker_attempts: int = 3,
                 memory_mb: int = 4096, checker: Literal["llm", "validator"] = "llm",
                 history: HistoryLayout = "append"):
        super().__init__()
        if max_rounds < 1:
            raise ValueError("max_rounds must be at least 1")
        self.task = task
        self.max_rounds = max_rounds
        self.use_checker = use_checker
        self.use_complexity = use_complexity
        self.scorer = scorer
        self.timeout_s = timeout_s
        self.checker_attempts = checker_attempts
        self.memory_mb = memory_mb
        if checker not in ("llm", "validator"):
            raise ValueError(f"checker must be 'llm' or 'validator', not {checker!r}")
        self.checker = checker
        if history not in ("append", "latest"):
            raise ValueError(f"history must be 'append' or 'latest', not {history!r}")
        self.layout = history  # not `history`: dspy.Module keeps its calls there
        self.task_llm = dspy.Predict(self.planner_signature())
        self.check_llm = dspy.Predict(WriteChecker)
        self.steer_llm = dspy.Predict(Steer)

    def forward(self, question: str, problem: Instance | None = None, **_: object) -> MethodResult:
        trace = Transcript()
        planner, steerer = Conversation(self.task_llm, self.layout), Conversation(self.steer_llm, self.layout)
        checker = Conversation(self.check_llm, self.layout)
        guidance, prior = "", ""
        answer = response_text = ""
        program_output: str | None = None
        stop_reason = "rounds_exhausted"
        rounds = 0
        for rnd in range(self.max_rounds):
            rounds = rnd + 1
            last = rnd == self.max_rounds - 1  # CheckLLM and SteerLLM are last asked a round before
            if self.layout == "latest":
                generated = planner.ask(question, guidance=guidance, prior_rounds=prior)
            else:
                generated = planner.ask(question, last=last, **({"guidance": guidance} if rnd else {}))
            planner.keep(reasoning=short(generated.reasoning, NOTE_CLIP),
                         program=short(generated.program, PROGRAM_CLIP) or "(no code)")
            response_text = f"{generated.reasoning or ''}\n{generated.program or ''}".strip()
            code = extract_code(generated.program) or extract_code(generated.reasoning)
            execution = None
            if code is not None:
                execution = ExecutionRecord.from_execution(
                    sandbox.run(code, timeout_s=self.timeout_s, memory_mb=self.memory_mb,
                                config=self.sandbox_config()))
                program_output = execution.stdout
            else:
                program_output = None
            answer, answer_source = answer_from(self.task, program_output, response_text)
            trace.append(ProgramRun(round=rnd, guidance=guidance, reasoning=generated.reasoning, program=code,
                                    no_code=code is None, execution=execution, answer=answer,
                                    answer_source=answer_source))
            if last:
                break  # forced acceptance: the last round's answer stands
            execution_text = execution.as_text() if execution else "(TaskLLM wrote no code)"
            if not self.use_checker:
                verdict = NO_CHECKER
            elif self.checker == "validator":
                verdict = self._validator_verdict(problem, answer, trace, rnd)
            else:
                verdict = self._check(checker, question, answer, execution_text, trace, rnd,
                                      last=rnd == self.max_rounds - 2)
            complexity = "(complexity checker disabled)"
            if self.use_complexity:
                report = score_program(code or "", self.scorer) if code else None
                complexity = report.summary if report else "TaskLLM wrote no code. The answer was not computed."
                trace.append(ComplexityCheck(round=rnd, report=report))
            steer = steerer.ask(question, last=rnd == self.max_rounds - 2, answer=short(answer, 3000),
                                execution_output=execution_text, checker_verdict=verdict, complexity_summary=complexity)
            steerer.keep(decision=steer.decision, guidance=steer.guidance or "")
            decision = (steer.decision or "continue").strip().lower()
            trace.append(SteerDecision(round=rnd, decision=decision, guidance=steer.guidance))
            if decision == "return":
                stop_reason = "returned"
                break
            if decision == "terminate":
                stop_reason = "terminated"
                break
            guidance = steer.guidance or ""
            prior += (f"Round {rnd + 1} program:\n{short(code, PROGRAM_CLIP) or '(no code)'}\n"
                      f"Guidance given: {short(guidance, NOTE_CLIP)}\n")
        return MethodResult(answer=answer, response_text=response_text, trace=trace, program_output=program_output,
                            rounds=rounds, stop_reason=stop_reason)

    def planner_signature(self) -> type[dspy.Signature]:
        """TaskLLM's signature."""
        return WritePlanner

    def sandbox_config(self) -> sandbox.SandboxConfig | None:
        """Extra sandbox settings for TaskLLM's programs (none: the sandbox's defaults; CheckLLM's never get any)."""
        return None

    def _validator_verdict(self, problem: Instance | None, answer: str, trace: Transcript, rnd: int) -> str:
        """The upper-bound checker: the task's own validator (not an LLM) judges the answer."""
        if problem is None:
            raise ValueError("checker='validator' needs the instance (call with problem=...)")
        verdict = self.task.check(problem, answer)
        text = "Correct" if verdict.valid else f"Incorrect: {verdict.code}: {verdict.message}"
        trace.append(ValidatorCheck(round=rnd, verdict=verdict))
        return text

    def _check(self, checker: Conversation, question: str, answer: str, execution_text: str, trace: Transcript,
               rnd: int, *, last: bool = False) -> str:
        """CheckLLM's verdict: its program's output, asking again when it writes no code or crashes
        (with the same request; a conversation goes on from the last reply)."""
        verdict = f"CheckLLM failed to produce a working checking program in {self.checker_attempts} attempts."
        reply = None
        for attempt in range(self.checker_attempts):
            reply = checker.ask(question, last=last, answer=short(answer, 3000),
                                execution_output=execution_text)
            code = extract_code(reply.check_program)
            if code is None:
                trace.append(CheckRun(round=rnd, attempt=attempt, program=code, failure="no code"))
                continue
            run = ExecutionRecord.from_execution(
                sandbox.run(code, timeout_s=self.timeout_s, memory_mb=self.memory_mb, stdin=answer))
            trace.append(CheckRun(round=rnd, attempt=attempt, program=code, execution=run))
            if run.exit_code == 0 and not run.timed_out and run.stdout.strip():
                verdict = short(run.stdout.strip(), 2000)
                break
        if reply is not None:
            checker.keep(check_program=short(reply.check_program, PROGRAM_CLIP) or "(no code)")
        return verdict
