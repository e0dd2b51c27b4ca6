"""The `oracle` model: a DSPy LM engine, needing no network, that answers every role from the task's
reference solver and validator.

It exists so the whole pipeline (prompts, adapters, parsing, sandbox, validation, results) runs
offline, in tests and in the README's first command. It is not an LLM and its results are never
reported as LLM results: every output names it `oracle`.

Each request is matched to its instance by finding the instance's prompt inside the request, and
to its role by the output fields the adapter asks for. The oracle computes in the harness and its
programs print literals, still run through the sandbox so the pipeline path is the same: TaskLLM
(and Code Answer) get a program printing the reference plan of the task's reference solver (the
stored one when present); CheckLLM gets a program printing the task validator's verdict on the
answer shown in its request; SteerLLM returns once the checker says `Correct` and otherwise passes the
checker's verdict back as guidance. Step-wise roles (ranking, proposing, reviewing) are answered
from the reference plan replayed through the task's incremental interface.
"""

from __future__ import annotations

import json
import re
import threading
from typing import Any

from dspy.adapters.chat_adapter import ChatAdapter, FieldInfoWithName
from dspy.lm15 import Message, Response, TextPart, Usage
from dspy.signatures.field import OutputField

from csp.tasks.base import Instance, Task
from csp.tasks.parsing import extract_answer
from csp.variants import get_variant

ORACLE_NAME = "oracle"
TOOLKIT_MARK = "csp_toolkit"  # named in the instructions of methods whose programs may import the toolkit
_OUTPUT_FIELDS = re.compile(r"Your output fields are:\s*(.*?)(?:\n\s*\n|All interactions)", re.DOTALL)
_FIELD = re.compile(r"^\s*\d+\.\s*`(\w+)`", re.MULTILINE)


class OracleError(RuntimeError):
    """A request the oracle cannot answer (no instance matches, or an unknown role)."""


def solver_program(task: Task, instance: Instance) -> str:
    """A program that prints the reference plan of `instance`, computed here in the harness.

    The plan is a literal: nothing of the benchmark (instances, solver, validator) is reachable from
    inside the sandbox, so the oracle computes outside and its program only prints."""
    reference = instance.reference or task.solve(instance)
    return ("# Oracle program: the plan of the task's reference solver, computed outside the sandbox.\n"
            f"print({'<<<' + reference.answer + '>>>'!r})\n")


def checker_program(task: Task, instance: Instance, answer: str) -> str:
    """A program that prints the task validator's verdict on `answer`, judged here in the harness.

    `answer` is the one the CheckLLM request shows (the method clips very long answers to 3000
    characters there, so a clipped answer is judged as clipped)."""
    verdict = task.check(instance.model_copy(update={"reference": None}), answer)
    text = "Correct" if verdict.valid else f"Incorrect: {verdict.code}: {verdict.message}"
    return f"# Oracle checker: the task validator's verdict, computed outside the sandbox.\nprint({text!r})\n"


def _rename_literals(code: str, words: Any) -> str:
    """`code` (fenced or not) with `words` applied to its string literals only, comments kept."""
    import ast

    fenced = code.startswith("```python\n")
    body = code[len("```python\n"):-3] if fenced else code

    class Literals(ast.NodeTransformer):
        def visit_Constant(self, node: ast.Constant) -> ast.Constant:
            return ast.Constant(words(node.value)) if isinstance(node.value, str) else node

    comments = [line for line in body.splitlines() if line.startswith("#")]
    renamed = ast.unparse(Literals().visit(ast.parse(body)))
    text = "\n".join([*comments, renamed]) + "\n"
    return _fence(text) if fenced else text


def _fence(code: str) -> str:
    return f"```python\n{code}```"


class OracleEngine:
    """A dspy.LM engine answering each role from the reference solver (see the module docstring)."""

    def __init__(self, task: Task, instances: list[Instance], variant: str = "plain"):
        self.task = task
        # Under a variant the requests speak its vocabulary: the oracle reads them back to plain
        # words with the matched instance's renaming and answers in the variant's words.
        self.variant = get_variant(variant)
        self._prompts = [(self.variant.prompt(task, inst), inst) for inst in instances]
        self._adapter = ChatAdapter()
        self._lock = threading.Lock()
        self.calls = 0

    def __deepcopy__(self, memo: dict) -> OracleEngine:
        # Engines are borrowed by their LMs: copies of a program share the one oracle.
        return self

    # -- engine protocol ----------------------------------------------------------------
    def complete(self, request: Any) -> Response:
        system = request.system if isinstance(request.system, str) else "".join(p.text for p in request.system or [])
        user = "\n".join(m.text or "" for m in request.messages if m.role == "user")
        fields = self._output_fields(system)
        # Only the last message is the current request: earlier turns may be few-shot demos of
        # other instances (compiled programs), which must not decide which instance is asked.
        last_user = next((m.text or "" for m in reversed(request.messages) if m.role == "user"), "")
        last = request.messages[-1].text or "" if request.messages else ""
        if self.variant.name == "plain":
            instance = owner = self._instance_for(last_user or system)
        else:
            owner, instance = self._variant_instance(last_user or system)
            last = self.variant.to_plain(self.task, owner, last)
        values = self._answer(fields, instance, last)
        values = self._dress(values, system, owner)
        text = self._adapter.format_field_with_value(
            {FieldInfoWithName(name=name, info=OutputField()): values.get(name, "") for name in fields})
        with self._lock:
            self.calls += 1
        # Token counts are those of the text exchanged (4 characters a token), so transcripts show
        # sizes; the oracle has no price and reports none.
        usage = Usage(input_tokens=(len(system) + len(user)) // 4, output_tokens=len(text) // 4,
                      total_tokens=(len(system) + len(user) + len(text)) // 4)
        return Response(id=None, model=ORACLE_NAME, message=Message.assistant([TextPart(text)]),
                        finish_reason="stop", usage=usage)

    def stream(self, request: Any):
        raise NotImplementedError("the oracle does not stream")

    def close(self) -> None:
        pass

    # -- answering -----------------------------------------------------------------------
    @staticmethod
    def _output_fields(system: str) -> list[str]:
        match = _OUTPUT_FIELDS.search(system)
        if not match:
            raise OracleError("the oracle only understands DSPy chat-adapter prompts")
        return _FIELD.findall(match.group(1))

    def _instance_for(self, text: str) -> Instance:
        for prompt, inst in self._prompts:
            if prompt in text:
                return inst
        rescene = _SCENE_READERS.get(self.task.name)
        if rescene is not None and self._prompts:
            # A closed loop re-describes the same instance with objects moved: the instance sharing
            # the most prompt lines is the scene, and the objects' new places are read from the text.
            lines = set(text.splitlines())
            _, base = max(self._prompts, key=lambda pair: len(lines.intersection(pair[0].splitlines())))
            moved = rescene(base, text)
            if moved is not None and self.task.prompt(moved) in text:
                return moved
        raise OracleError("no instance of the oracle's task matches this request")

    def _variant_instance(self, text: str) -> tuple[Instance, Instance]:
        """(the instance whose renaming the request uses, the instance it asks about, e.g. a moved scene)."""
        for prompt, inst in self._prompts:
            if prompt in text:
                return inst, inst
        lines = set(text.splitlines())
        _, base = max(self._prompts, key=lambda pair: len(lines.intersection(pair[0].splitlines())))
        plain = self.variant.to_plain(self.task, base, text)
        rescene = _SCENE_READERS.get(self.task.name)
        moved = rescene(base, plain) if rescene is not None else None
        if moved is not None and self.task.prompt(moved) in plain:
            return base, moved
        raise OracleError("no instance of the oracle's task matches this request")

    def _dress(self, values: dict[str, Any], system: str, owner: Instance) -> dict[str, Any]:
        """Answers as the asking method expects them: in the variant's words; toolkit programs import it."""
        if "program" in values and TOOLKIT_MARK in system:
            # The toolkit methods' programs import csp_toolkit, so a run shows the sandbox exposes it.
            values["program"] = values["program"].replace("```python\n", "```python\nimport csp_toolkit  # noqa: F401\n", 1)
        if self.variant.name == "plain":
            return values

        def words(text: str) -> str:
            return self.variant.to_variant(self.task, owner, text)

        def rename(name: str, value: Any) -> Any:
            if name in ("decision", "next_tool_name"):
                return value
            if name in ("program", "check_program", "code"):
                return _rename_literals(value, words)
            if isinstance(value, dict):
                return {k: rename(k, v) for k, v in value.items()}
            return words(value) if isinstance(value, str) else value

        return {name: rename(name, value) for name, value in values.items()}

    def _reference_answer(self, instance: Instance) -> str:
        reference = instance.reference or self.task.solve(instance)
        return f"<<<{reference.answer}>>>"

    def _answer(self, fields: list[str], instance: Instance, last: str) -> dict[str, Any]:
        task = self.task
        if "program" in fields:  # TaskLLM and the Code Answer baseline
            return {"reasoning": "Oracle: the task's reference solver computes the plan.",
                    "program": _fence(solver_program(task, instance))}
        if "check_program" in fields:
            return {"check_program": _fence(checker_program(task, instance, _field_value(last, "answer")))}
        if "decision" in fields:
            verdict = _field_value(last, "checker_verdict")
            if verdict.startswith("Incorrect"):
                return {"decision": "continue", "guidance": f"The checker found a violation: {verdict}"}
            return {"decision": "return", "guidance": ""}
        if "next_tool_name" in fields:  # the code-interpreter agent (ReAct)
            if "[[ ## observation_0 ## ]]" in last or "observation_0" in last:
                return {"next_thought": "The program printed the plan.", "next_tool_name": "finish",
                        "next_tool_args": {}}
            return {"next_thought": "Run the reference solver.", "next_tool_name": "python",
                    "next_tool_args": {"code": solver_program(task, instance)}}
        if "answer" in fields:
            observed = _field_value(last, "trajectory")
            if "<<<" in observed:  # the agent's final answer: what its python tool printed
                return {"reasoning": "Oracle: the answer the program printed.",
                        "answer": f"<<<{extract_answer(observed)}>>>"}
            return {"reasoning": "Oracle: the reference plan.", "answer": self._reference_answer(instance)}
        from csp import oracle_steps  # step-wise roles, kept apart: they replay plans

        return oracle_steps.answer(task, instance, fields, last)


_POSITIONED = re.compile(r"^- ((?:box|bowl)_\S+) \((\w+)\) .*? at \((-?\d+(?:\.\d+)?), (-?\d+(?:\.\d+)?)\)$",
                         re.MULTILINE)


def _boxnet3d_scene(instance: Any, text: str) -> Instance | None:
    """`instance` with boxes and bowls where a re-planning prompt says they now are (None if unsaid)."""
    places = {m[1]: [float(m[3]), float(m[4])] for m in _POSITIONED.finditer(text)}
    if not set(instance.boxes) <= set(places):
        return None
    boxes = {n: b.model_copy(update={"position": places[n]}) for n, b in instance.boxes.items()}
    bowls = {n: b.model_copy(update={"center": places.get(n, b.center)}) for n, b in instance.bowls.items()}
    # The stored reference solves the original scene, not this one: the solver must plan afresh.
    return instance.model_copy(update={"boxes": boxes, "bowls": bowls, "reference": None})


# Tasks whose closed loop re-prompts with a changed scene, and how to read the scene back.
_SCENE_READERS = {"boxnet3d": _boxnet3d_scene}


def _field_value(text: str, name: str) -> str:
    """The value of one `[[ ## name ## ]]` field in a chat-adapter message."""
    match = re.search(rf"\[\[ ## {name} ## \]\]\s*(.*?)(?=\[\[ ## |\Z)", text, re.DOTALL)
    return match.group(1).strip() if match else ""


def loads_list(text: str) -> list[Any]:
    try:
        value = json.loads(text)
    except json.JSONDecodeError:
        return []
    return value if isinstance(value, list) else []
