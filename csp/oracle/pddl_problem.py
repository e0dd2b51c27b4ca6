"""The oracle's PDDL problem (LLM+P): the task's own encoding of the instance, written in the harness.

What it exercises: the signature, the worked example, Fast Downward on the problem inside the sandbox, and the
plan's mapping back to the task's answer. What it does not: a translation from the question's words (the
encoding reads the instance itself), nor any of the planner's refusals.
"""

from __future__ import annotations

from typing import Any

from csp.oracle.registry import OracleError, responds_to
from csp.planner_signatures import WritePddlProblem
from csp.tasks.base import Instance, Task
from csp.tasks.pddl.encoding import encoding_of


@responds_to(WritePddlProblem)
def write_pddl_problem(task: Task[Any, Any], instance: Instance, **_: Any) -> dict[str, Any]:
    """LLM+P: the encoding's problem of the instance."""
    encoding = encoding_of(task)
    if encoding is None:
        raise OracleError(f"{task.name} has no PDDL encoding to answer with")
    return {"problem_pddl": encoding.problem(instance)}
