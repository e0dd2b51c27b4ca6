"""The oracle's answers for the program-writing roles and the baselines: TaskLLM and Code Answer print the
reference plan, CheckLLM prints the validator's verdict, SteerLLM follows that verdict, the direct answer
and the code interpreter's agent give the reference plan.

The oracle computes in the harness and its programs print literals, still run through the sandbox so
the pipeline path is the same. The reference plan is the task's stored one when present, else its
reference solver's.
"""

from __future__ import annotations

from typing import Any

import dspy

from csp.oracle.registry import responds_to
from csp.signatures import (
    AnswerDirectly,
    InterpretWithPython,
    Steer,
    WriteChecker,
    WritePlanner,
    WriteProgram,
)
from csp.tasks.base import Instance, Task


def solver_program(task: Task, instance: Instance) -> str:
    """A program that prints the reference plan of `instance`, computed here in the harness.

    The plan is a literal: nothing of the benchmark (instances, solver, validator) is reachable from
    inside the sandbox, so the oracle computes outside and its program only prints."""
    return ("# Oracle program: the plan of the task's reference solver, computed outside the sandbox.\n"
            f"print({reference_answer(task, instance)!r})\n")


def checker_program(task: Task, instance: Instance, answer: str) -> str:
    """A program that prints the task validator's verdict on `answer`, judged here in the harness.

    `answer` is the one the CheckLLM request shows (the method clips very long answers to 3000
    characters there, so a clipped answer is judged as clipped)."""
    verdict = task.check(instance.model_copy(update={"reference": None}), answer)
    text = "Correct" if verdict.valid else f"Incorrect: {verdict.code}: {verdict.message}"
    return f"# Oracle checker: the task validator's verdict, computed outside the sandbox.\nprint({text!r})\n"


def reference_answer(task: Task, instance: Instance) -> str:
    """The reference plan's answer text, wrapped in <<< >>>."""
    reference = instance.reference or task.solve(instance)
    return f"<<<{reference.answer}>>>"


def fence(code: str) -> str:
    """`code` in a ```python block, as the program fields ask."""
    return f"```python\n{code}```"


@responds_to(WritePlanner, WriteProgram)
def write_program(task: Task, instance: Instance, **_: Any) -> dict[str, Any]:
    """TaskLLM and Code Answer: a program printing the reference plan."""
    return {"reasoning": "Oracle: the task's reference solver computes the plan.",
            "program": fence(solver_program(task, instance))}


@responds_to(WriteChecker)
def write_checker(task: Task, instance: Instance, *, answer: str, **_: Any) -> dict[str, Any]:
    """CheckLLM: a program printing the validator's verdict on the answer shown."""
    # The answer as the chat adapter shows it, without the whitespace around a field.
    return {"check_program": fence(checker_program(task, instance, answer.strip()))}


@responds_to(Steer)
def steer(task: Task, instance: Instance, *, checker_verdict: str, **_: Any) -> dict[str, Any]:
    """SteerLLM: return once the checker says the answer is correct, else pass its verdict back as guidance."""
    verdict = checker_verdict.strip()
    if verdict.startswith("Incorrect"):
        return {"decision": "continue", "guidance": f"The checker found a violation: {verdict}"}
    return {"decision": "return", "guidance": ""}


@responds_to(AnswerDirectly)
def answer_directly(task: Task, instance: Instance, **_: Any) -> dict[str, Any]:
    """Only Question: the reference plan."""
    return {"answer": reference_answer(task, instance)}


def _agent_signatures(signature: type[dspy.Signature]) -> tuple[type[dspy.Signature], type[dspy.Signature]]:
    """The signatures DSPy's ReAct derives from `signature`: its tool-choosing step and its final extraction."""
    agent = dspy.ReAct(signature, tools=[])
    return agent.react.signature, agent.extract.predict.signature


AGENT_STEP, AGENT_ANSWER = _agent_signatures(InterpretWithPython)


@responds_to(AGENT_STEP)
def agent_step(task: Task, instance: Instance, *, trajectory: str, **_: Any) -> dict[str, Any]:
    """The code interpreter's agent: run the reference solver's program once, then finish."""
    if "observation_0" in trajectory:
        return {"next_thought": "The program printed the plan.", "next_tool_name": "finish", "next_tool_args": {}}
    return {"next_thought": "Run the reference solver.", "next_tool_name": "python",
            "next_tool_args": {"code": solver_program(task, instance)}}


@responds_to(AGENT_ANSWER)
def agent_answer(task: Task, instance: Instance, **_: Any) -> dict[str, Any]:
    """The code interpreter's final answer: the reference plan (the one its program printed)."""
    return {"reasoning": "Oracle: the reference plan.", "answer": reference_answer(task, instance)}
