"""The `oracle` model: a DSPy LM engine, needing no network, that answers every role from the task's
reference solver and validator.

It exists so the whole pipeline (prompts, adapters, parsing, sandbox, validation, results) runs
offline, in tests and in the README's first command. It is not an LLM and its results are never
reported as LLM results: every output names it `oracle`.

Each request is answered from the call context (csp.context): the instance under evaluation and the
calling predictor's signature and input values pick the responder registered for that signature
(csp.oracle.registry; the responders are csp.oracle.roles and csp.oracle.steps). Where no call context
reaches the engine (a call made outside `csp.context.evaluating`, or a loopback HTTP server answering
in its own thread), the request's text is read back instead (csp.oracle.wire). Under a variant the
request speaks its vocabulary: inputs are read back to plain words with the evaluated instance's
renaming, and answers are given in the variant's words.
"""

from __future__ import annotations

import ast
import functools
import threading
from collections.abc import Callable
from typing import Any

from dspy.adapters.chat_adapter import ChatAdapter, FieldInfoWithName
from dspy.lm15 import Message, Response, TextPart, Usage
from dspy.signatures.field import OutputField
from pydantic import BaseModel, ConfigDict, Field

from csp.context import PredictorCall, current_call, current_instance, evaluated_instance
from csp.oracle import general_program, pddl_problem, roles, search_functions, steps  # noqa: F401  (registers the responders)
from csp.oracle.registry import OracleError, responder_for
from csp.oracle.roles import fence
from csp.oracle.wire import instance_in, read_call
from csp.tasks.base import Instance, Task
from csp.text_tokens import CHARS_PER_TOKEN
from csp.variants import get_variant

ORACLE_NAME = "oracle"
TOOLKIT_MARK = "csp_toolkit"  # named in the instructions of methods whose programs may import the toolkit
# Output fields holding programs (their string literals are renamed under a variant) and fields that
# hold names of the method's own vocabulary (never renamed).
_PROGRAM_FIELDS = ("program", "check_program", "code")
_VERBATIM_FIELDS = ("decision", "next_tool_name")


class Asked(BaseModel):
    """A request as the oracle answers it: the call, the instance it is about and whose renaming it speaks."""

    model_config = ConfigDict(arbitrary_types_allowed=True, frozen=True)

    call: PredictorCall = Field(description="the predictor's signature and its input values, in plain words")
    instance: Instance = Field(description="the instance asked about (a closed loop's scene as it is now)")
    owner: Instance = Field(description="the instance evaluated, whose renaming a variant's words follow")
    toolkit: bool = Field(description="whether the method's programs may import csp_toolkit")


def _rename_literals(code: str, words: Callable[[str], str]) -> str:
    """`code` (fenced or not) with `words` applied to its string literals only, comments kept."""
    fenced = code.startswith("```python\n")
    body = code[len("```python\n"):-3] if fenced else code

    class Literals(ast.NodeTransformer):
        def visit_Constant(self, node: ast.Constant) -> ast.Constant:
            return ast.Constant(words(node.value)) if isinstance(node.value, str) else node

    comments = [line for line in body.splitlines() if line.startswith("#")]
    renamed = ast.unparse(Literals().visit(ast.parse(body)))
    text = "\n".join([*comments, renamed]) + "\n"
    return fence(text) if fenced else text


class OracleEngine:
    """A dspy.LM engine answering each role from the reference solver (see the module docstring)."""

    def __init__(self, task: Task, instances: list[Instance] | None = None, variant: str = "plain"):
        self.task = task
        self.variant = get_variant(variant)
        self._instances = list(instances or [])  # only read where a request's text must name its instance
        self._adapter = ChatAdapter()
        self._lock = threading.Lock()
        self.calls = 0

    def __deepcopy__(self, memo: dict[int, Any]) -> OracleEngine:
        # Engines are borrowed by their LMs: copies of a program share the one oracle.
        return self

    # -- engine protocol ----------------------------------------------------------------
    def complete(self, request: Any) -> Response:
        system = request.system if isinstance(request.system, str) else "".join(p.text for p in request.system or [])
        user = "\n".join(m.text or "" for m in request.messages if m.role == "user")
        asked = self._asked(system, request)
        values = self._dress(self.respond(asked), asked)
        text = self._adapter.format_field_with_value(
            {FieldInfoWithName(name=name, info=OutputField()): values.get(name, "")
             for name in asked.call.signature.output_fields})
        with self._lock:
            self.calls += 1
        # Token counts are those of the text exchanged (4 characters a token), so transcripts show
        # sizes; the oracle has no price and reports none.
        usage = Usage(input_tokens=(len(system) + len(user)) // CHARS_PER_TOKEN, output_tokens=len(text) // CHARS_PER_TOKEN,
                      total_tokens=(len(system) + len(user) + len(text)) // CHARS_PER_TOKEN)
        return Response(id=None, model=ORACLE_NAME, message=Message.assistant([TextPart(text)]),
                        finish_reason="stop", usage=usage)

    def stream(self, request: Any) -> Any:
        raise NotImplementedError("the oracle does not stream")

    def close(self) -> None:
        pass

    # -- answering -----------------------------------------------------------------------
    def respond(self, asked: Asked) -> dict[str, Any]:
        """Output values in plain words from the responder registered for the call's signature."""
        return responder_for(asked.call.signature)(self.task, asked.instance, **asked.call.inputs)

    def _asked(self, system: str, request: Any) -> Asked:
        """The call and instance from the call context, else read back from the request's text."""
        call, instance, owner = current_call(), current_instance(), evaluated_instance()
        toolkit = call is not None and TOOLKIT_MARK in call.signature.instructions
        # Only the last message is the current request: earlier turns may be few-shot demos of
        # other instances (compiled programs), which must not decide what is asked.
        last_user = next((m.text or "" for m in reversed(request.messages) if m.role == "user"), "")
        if call is None:
            call, toolkit = read_call(system, last_user), TOOLKIT_MARK in system
        if instance is None or owner is None:
            instance = owner = self._instance_asked(request.messages, system)
        if owner is None or instance is None:
            raise OracleError("no instance of the oracle's task matches this request")
        inputs = {name: self._plain(owner, value) for name, value in call.inputs.items()}
        return Asked(call=call.model_copy(update={"inputs": inputs}), instance=instance, owner=owner, toolkit=toolkit)

    def _instance_asked(self, messages: list[Any], system: str) -> Instance | None:
        """The instance of the latest user turn that holds a question: a conversation asks it in its first turn
        only, after any demos of other instances, so the search runs from the last turn back."""
        for text in [m.text or "" for m in reversed(messages) if m.role == "user"] or [system]:
            found = instance_in(text, self._prompts)
            if found is not None:
                return found
        return None

    @functools.cached_property
    def _prompts(self) -> list[tuple[str, Instance]]:
        return [(self.variant.prompt(self.task, inst), inst) for inst in self._instances]

    def _plain(self, owner: Instance, value: Any) -> Any:
        """An input value in plain words (under a variant, read back with `owner`'s renaming)."""
        if self.variant.name == "plain":
            return value
        if isinstance(value, str):
            return self.variant.to_plain(self.task, owner, value)
        if isinstance(value, list):
            return [self._plain(owner, item) for item in value]
        return value

    def _dress(self, values: dict[str, Any], asked: Asked) -> dict[str, Any]:
        """Answers as the asking method expects them: in the variant's words; toolkit programs import it."""
        if "program" in values and asked.toolkit:
            # The toolkit methods' programs import csp_toolkit, so a run shows the sandbox exposes it.
            values["program"] = values["program"].replace("```python\n", "```python\nimport csp_toolkit  # noqa: F401\n", 1)
        if self.variant.name == "plain":
            return values

        def words(text: str) -> str:
            return self.variant.to_variant(self.task, asked.owner, text)

        def rename(name: str, value: Any) -> Any:
            if name in _VERBATIM_FIELDS:
                return value
            if name in _PROGRAM_FIELDS:
                return _rename_literals(value, words)
            if isinstance(value, dict):
                return {k: rename(k, v) for k, v in value.items()}
            return words(value) if isinstance(value, str) else value

        return {name: rename(name, value) for name, value in values.items()}
