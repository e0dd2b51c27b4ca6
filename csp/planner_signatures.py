"""Typed DSPy signatures of the code-planning methods: LLM+P (WritePddlProblem), Thought of Search and AutoToS
(WriteSearchFunctions), generalized planning (WriteGeneralPlanner).

Each has an oracle responder in csp.oracle; tests/oracle/test_coverage.py fails naming any that has none."""

from __future__ import annotations

import dspy


class WriteSearchFunctions(dspy.Signature):
    """Write Python functions that let a generic search solve the planning question: `initial_state()`
    returning the start state in a representation of your choice (built from the question), `successors(state)`
    returning a list of `(step, next_state)` pairs for every step possible in `state`, and `is_goal(state)`
    returning True exactly on goal states; optionally `heuristic(state)`, an admissible estimate of the steps
    left (then A* is used, else breadth-first search). A step is one action text written exactly in the syntax
    of the examples, or, when several robots act at once, a list of such texts. Do not change the state given
    to `successors`; do not search yourself, and do not print the plan: the search does."""

    question: str = dspy.InputField(desc="the planning task")
    action_syntax: str = dspy.InputField(desc="examples of action texts (the actions legal in the initial state)")
    feedback: str = dspy.InputField(desc="what was wrong with your previous functions; empty at first")
    reasoning: str = dspy.OutputField(desc="the state representation and how steps change it")
    program: str = dspy.OutputField(desc="the functions, in a ```python fenced block")


class WritePddlProblem(dspy.Signature):
    """Translate a planning question into a PDDL problem for the given domain, as in the example. Use only the
    domain's types, predicates and constants; name the objects of the question; state its initial state and
    goal completely. Reply with the problem only, starting with `(define (problem`."""

    domain: str = dspy.InputField(desc="the PDDL domain")
    example_question: str = dspy.InputField(desc="an example question of the same domain")
    example_problem: str = dspy.InputField(desc="the PDDL problem of the example question")
    question: str = dspy.InputField(desc="the question to translate")
    problem_pddl: str = dspy.OutputField(desc="the PDDL problem of the question")


class WriteGeneralPlanner(dspy.Signature):
    """Write one Python program that solves every problem of this planning domain, not only the examples: it
    reads one problem's question from standard input and prints the answer in the exact format the question
    asks for, wrapped in <<< and >>>. First summarise the domain and a general strategy, then implement it.
    Fix the program when feedback from the training problems is given."""

    domain: str = dspy.InputField(desc="the planning domain")
    training_problems: str = dspy.InputField(desc="two training problems of the domain, as questions")
    feedback: str = dspy.InputField(desc="what went wrong on a training problem with your last program; empty at first")
    reasoning: str = dspy.OutputField(desc="the domain's summary and the general strategy")
    program: str = dspy.OutputField(desc="the complete Python program, in a ```python fenced block")
