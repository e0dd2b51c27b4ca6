"""Typed DSPy signatures of every LLM role: TaskLLM, CheckLLM, SteerLLM and the baselines' roles.

Each signature a method's predictor asks with needs an oracle responder (`@responds_to` in csp.oracle),
so offline runs answer it; tests/oracle/test_coverage.py fails naming any signature without one."""

from __future__ import annotations

import functools
from typing import Literal

import dspy

Decision = Literal["return", "terminate", "continue"]

# The CSP roles' earlier rounds on this instance, sent as the conversation's earlier turns (not as a field).
CONVERSATION = "earlier rounds of this instance, as earlier turns of the conversation"


class WritePlanner(dspy.Signature):
    """You are TaskLLM. Solve the planning question by writing one complete, self-contained Python
    program that searches, optimises or otherwise computes the plan symbolically (search, constraint
    solving, graph algorithms), checks the constraints of the question, and prints the final answer
    in the exact format the question asks for, wrapped in <<< and >>>. Do not hard-code the answer.
    Follow the guidance when there is any."""

    question: str = dspy.InputField(desc="the planning task, with its answer format")
    guidance: str = dspy.InputField(desc="SteerLLM's guidance for this round; empty in the first round")
    prior_rounds: str = dspy.InputField(desc="what earlier rounds tried; empty in the first round")
    conversation: dspy.History = dspy.InputField(desc=CONVERSATION)
    reasoning: str = dspy.OutputField(desc="brief reasoning about the approach before the code")
    program: str = dspy.OutputField(desc="the complete Python program, in a ```python fenced block")


class WriteChecker(dspy.Signature):
    """You are CheckLLM. Write one complete Python program that checks whether the answer satisfies
    every constraint of the question (legality of each step, goal reached, limits). The program
    must print exactly `Correct` when the answer is valid, otherwise the first violated condition.
    The answer text is also given to the program on standard input."""

    question: str = dspy.InputField(desc="the planning task")
    answer: str = dspy.InputField(desc="the answer to check")
    execution_output: str = dspy.InputField(desc="what TaskLLM's program printed")
    conversation: dspy.History = dspy.InputField(desc=CONVERSATION)
    check_program: str = dspy.OutputField(desc="the complete checking program, in a ```python fenced block")


class Steer(dspy.Signature):
    """You are SteerLLM, steering TaskLLM towards a correct plan. Read the question and this round's
    report: the answer, the program's execution output, CheckLLM's verdict and the complexity
    summary. Decide `return` (the answer is correct; stop), `terminate` (give up; further rounds
    will not help) or `continue` (write guidance for TaskLLM's next program: what went wrong and
    which symbolic approach to take, e.g. a search, a solver or stricter constraint checks)."""

    question: str = dspy.InputField(desc="the planning task")
    answer: str = dspy.InputField(desc="the answer of this round")
    execution_output: str = dspy.InputField(desc="stdout and stderr of TaskLLM's program")
    checker_verdict: str = dspy.InputField(desc="CheckLLM's verdict on the answer, or 'no checker'")
    complexity_summary: str = dspy.InputField(desc="the Symbolic Complexity Checker's summary")
    conversation: dspy.History = dspy.InputField(desc=CONVERSATION)
    decision: Decision = dspy.OutputField(desc="return, terminate or continue")
    guidance: str = dspy.OutputField(desc="guidance for the next TaskLLM round; empty unless continuing")


class AnswerDirectly(dspy.Signature):
    """Answer the planning question. Give the final answer in the exact format the question asks
    for, wrapped in <<< and >>>."""

    question: str = dspy.InputField(desc="the planning task, with its answer format")
    answer: str = dspy.OutputField(desc="the final answer, wrapped in <<< and >>>")


class WriteProgram(dspy.Signature):
    """Think step by step, then write one complete Python program that computes the answer to the
    planning question and prints it in the exact format the question asks for, wrapped in <<< and
    >>>."""

    question: str = dspy.InputField(desc="the planning task, with its answer format")
    reasoning: str = dspy.OutputField(desc="step-by-step reasoning")
    program: str = dspy.OutputField(desc="the complete Python program, in a ```python fenced block")


class InterpretWithPython(dspy.Signature):
    """Solve the planning question. You may run Python code with the `python` tool as often as
    you need (each call is a fresh program; print what you want to see). Finish with the final
    answer in the exact format the question asks for, wrapped in <<< and >>>."""

    question: str = dspy.InputField(desc="the planning task, with its answer format")
    answer: str = dspy.OutputField(desc="the final answer, wrapped in <<< and >>>")


class RankActions(dspy.Signature):
    """You are choosing the next action of a plan. Given the task, the actions taken so far and the
    current state, rank the candidate actions from most to least useful for reaching the goal."""

    question: str = dspy.InputField(desc="the planning task")
    history: str = dspy.InputField(desc="actions taken so far, one per line")
    state: str = dspy.InputField(desc="the current state")
    candidates: list[str] = dspy.InputField(desc="the candidate next actions")
    ranking: list[int] = dspy.OutputField(desc="0-based indices of the candidates, best first")


class ProposeStep(dspy.Signature):
    """You are the central planner of a team of robots. Propose the next joint step: at most one
    action per robot, chosen from the legal actions, that moves the team towards the goal. Take the
    robots' objections into account when there are any."""

    question: str = dspy.InputField(desc="the planning task")
    history: str = dspy.InputField(desc="steps executed so far")
    state: str = dspy.InputField(desc="the current state")
    legal_actions: str = dspy.InputField(desc="the legal actions, one per line")
    feedback: str = dspy.InputField(desc="objections of the robots or syntax errors to fix; may be empty")
    step: list[str] = dspy.OutputField(desc="the actions of this step, copied exactly from the legal actions")


class ReviewStep(dspy.Signature):
    """You are one robot of a team. The central planner proposed the step below. Answer exactly
    `I Agree` if your part of it is sensible, otherwise state your objection in one sentence."""

    question: str = dspy.InputField(desc="the planning task")
    robot: str = dspy.InputField(desc="your name")
    history: str = dspy.InputField(desc="steps executed so far")
    state: str = dspy.InputField(desc="the current state")
    proposed_step: list[str] = dspy.InputField(desc="the proposed actions of this step")
    reply: str = dspy.OutputField(desc="`I Agree` or one objection")


TOOLKIT_NOTE = """

Your program may import the planning toolkit `csp_toolkit` (installed; e.g. `from csp_toolkit import search,
cpsat, assignment, geometry, sampling`). Use it where it fits the problem; the standard library, numpy, scipy,
networkx, shapely and OR-Tools are available too. Its API, one function a line:
"""


@functools.cache
def with_toolkit(signature: type[dspy.Signature]) -> type[dspy.Signature]:
    """`signature` whose instructions also list csp_toolkit's API (generated from its docstrings)."""
    from csp_toolkit.api import api_text

    return signature.with_instructions(signature.instructions + TOOLKIT_NOTE + api_text())
