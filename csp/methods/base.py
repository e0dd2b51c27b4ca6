"""What every method shares: code extraction, the answer's choice and the role binding."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

from csp.methods.result import AnswerSource
from csp.provenance import Role
from csp.tasks.base import ParseError, Task

if TYPE_CHECKING:  # csp.methods stays light to import: task modules (and sandboxed programs) read its result types
    import dspy

_PY_FENCE = re.compile(r"```(?:python|py|Python)?[ \t]*\n(.*?)```", re.DOTALL)


def extract_code(text: str | None) -> str | None:
    """The longest fenced Python block in `text`, or the text itself when it parses as a program."""
    if not text:
        return None
    blocks = [b for b in _PY_FENCE.findall(text) if b.strip()]
    if blocks:
        return max(blocks, key=len)
    import ast

    try:
        tree = ast.parse(text)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return None
    # A bare expression such as a sentence that happens to parse is not a program.
    return text if any(not isinstance(node, ast.Expr) for node in tree.body) else None


def answer_from(task: Task, program_output: str | None, response_text: str) -> tuple[str, AnswerSource]:
    """One final answer: the program's output if it parses as an answer, else the response text."""
    if program_output and not isinstance(parse_safely(task, program_output), ParseError):
        return program_output, "program_output"
    return response_text, "response_text"


def parse_safely(task: Task, text: str) -> Any:
    """`task.parse`, with any crash of the parser on hostile text (deep nesting, huge output) a ParseError.

    Whatever a program prints must become a verdict, never an exception that loses the run's trace."""
    try:
        return task.parse(text)
    except Exception as exc:  # RecursionError, MemoryError, a parser bug: the text is not an answer
        return ParseError(code="unparseable", message=f"the answer text broke the parser: {type(exc).__name__}")


def short(text: str | None, limit: int = 1500) -> str:
    """A text clipped for prompts, marking what was cut."""
    if not text:
        return ""
    return text if len(text) <= limit else text[: limit // 2] + "\n...[clipped]...\n" + text[-limit // 2 :]


# -- which model serves each predictor ---------------------------------------------------------------
def role_of(program: dspy.Module, predictor_name: str) -> Role:
    """The model role (task, check, steer) the method declares for one of its predictors (`ROLES` on its class).

    A key names a predictor or a module holding predictors (`agent` covers `agent.react`)."""
    roles: dict[str, Role] = getattr(type(program), "ROLES", {})
    for prefix, role in roles.items():
        if predictor_name == prefix or predictor_name.startswith(prefix + "."):
            return role
    raise ValueError(f"{type(program).__name__} declares no role for its predictor {predictor_name!r} (ROLES)")
