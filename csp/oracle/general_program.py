"""The oracle's general program (generalized planning), computed in the harness.

The program is a table: the sha256 of each question (the two training problems and every test instance
of the task) to its reference answer (stored, else the task's solver's), looked up from the question the
program reads on standard input. Nothing of the benchmark but these literals reaches the sandbox.

What it exercises: the signature, the debugging rounds on the training problems with the validator's
feedback, the one program shared by every instance of a run, its run on each test instance from standard
input, and the amortised cost. What it does not: generalisation (a question outside the table gets an
empty answer), nor any repair from feedback.
"""

from __future__ import annotations

import hashlib
from typing import Any

from csp.oracle.registry import responds_to
from csp.oracle.roles import fence, reference_answer
from csp.planner_signatures import WriteGeneralPlanner
from csp.tasks.base import Instance, Task
from csp.tasks.store import training_problems


def question_key(question: str) -> str:
    """How the program finds a question in its table."""
    return hashlib.sha256(question.strip().encode()).hexdigest()


def table_program(task: Task[Any, Any]) -> str:
    """The table program of the module docstring."""
    from csp.tasks.store import load_instances

    answers = {question_key(task.prompt(inst)): reference_answer(task, inst)
               for inst in [*training_problems(task.name), *load_instances(task.name)]}
    return ("# Oracle program: reference answers by question, computed outside the sandbox.\n"
            "import hashlib, sys\n"
            f"ANSWERS = {answers!r}\n"
            "key = hashlib.sha256(sys.stdin.read().strip().encode()).hexdigest()\n"
            "print(ANSWERS.get(key, '<<<>>>'))\n")


@responds_to(WriteGeneralPlanner)
def write_general_planner(task: Task[Any, Any], instance: Instance, **_: Any) -> dict[str, Any]:
    """Generalized planning: the table of reference answers."""
    return {"reasoning": "Oracle: the reference answers of the family's problems.", "program": fence(table_program(task))}
