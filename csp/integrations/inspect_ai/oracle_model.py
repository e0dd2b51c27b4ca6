"""csp's oracle as an inspect model, `--model csp/oracle`: every request answered from the task's reference solver,
offline, so the bridge runs end to end without a provider. It is not an LLM and inspect's logs name it `csp/oracle`.

A request framed by DSPy's chat adapter (a csp method's role) is answered as that role; a bare question (inspect's
own `generate()` solver) is answered as csp's only_question method would be. The instance is found by its prompt
in the request, among the task splits this process's csp tasks were built for first (`-M task=NAME` names a
task; `-M split=NAME` its split, default test).
"""

from __future__ import annotations

import functools
from typing import Any

from dspy.lm15 import Message, Request
from inspect_ai.model import ChatMessage, GenerateConfig, ModelAPI, ModelOutput, ModelUsage, modelapi
from inspect_ai.tool import ToolChoice, ToolInfo

from csp.context import PredictorCall
from csp.oracle.engine import ORACLE_NAME, Asked, OracleEngine
from csp.oracle.registry import OracleError
from csp.oracle.wire import instance_in
from csp.signatures import AnswerDirectly
from csp.tasks.base import all_task_names, get_task
from csp.tasks.store import load_instances
from csp.text_tokens import CHARS_PER_TOKEN

# The (task, split) pairs csp's inspect tasks were built for in this process, searched first for an instance.
_BUILT_FOR: list[tuple[str, str]] = []


def note_task(name: str, split: str) -> None:
    """Remember that an inspect task over csp's task `name` and `split` was built, so the oracle looks there first."""
    if (name, split) not in _BUILT_FOR:
        _BUILT_FOR.append((name, split))


@functools.cache
def _engine(task_name: str, split: str) -> OracleEngine:
    return OracleEngine(get_task(task_name), load_instances(task_name, split))


def _turns(input: list[ChatMessage]) -> tuple[str, list[Message]]:
    system = "\n".join(m.text for m in input if m.role == "system")
    turns = [Message.assistant(m.text) if m.role == "assistant" else Message.user(m.text)
             for m in input if m.role in ("user", "assistant")]
    return system, turns


@modelapi(name="csp")
class CspOracleAPI(ModelAPI):
    """The inspect model provider `csp`; its one model is `oracle`."""

    def __init__(self, model_name: str, base_url: str | None = None, api_key: str | None = None,
                 config: GenerateConfig = GenerateConfig(), task: str | None = None, split: str = "test",
                 **model_args: Any) -> None:
        super().__init__(model_name, base_url, api_key, [], config)
        if model_name != ORACLE_NAME:
            raise ValueError(f"the csp model provider has one model, csp/{ORACLE_NAME}, not csp/{model_name}")
        if task is not None:
            get_task(task)  # an unknown name fails at once, with the list of known tasks
        self.task, self.split = task, split

    def _candidates(self) -> list[tuple[str, str]]:
        if self.task is not None:
            return [(self.task, self.split)]
        return list(dict.fromkeys([*_BUILT_FOR, *((name, self.split) for name in all_task_names())]))

    def answer(self, system: str, turns: list[Message]) -> str:
        """The oracle's reply text to one request."""
        last_user = next((m.text or "" for m in reversed(turns) if m.role == "user"), "")
        for name, split in self._candidates():
            engine = _engine(name, split)
            instance = instance_in(last_user or system, engine._prompts)
            if instance is None:
                continue
            if "Your output fields are:" in system:  # a csp method's role, framed by DSPy's chat adapter
                response = engine.complete(Request(model=ORACLE_NAME, system=system, messages=tuple(turns)))
                return response.message.text or ""
            asked = Asked(call=PredictorCall(signature=AnswerDirectly, inputs={"question": last_user}),
                          instance=instance, owner=instance, toolkit=False)
            return str(engine.respond(asked).get("answer", ""))
        raise OracleError("no instance of a csp task matches this request")

    async def generate(self, input: list[ChatMessage], tools: list[ToolInfo], tool_choice: ToolChoice,
                       config: GenerateConfig) -> ModelOutput:
        system, turns = _turns(input)
        text = self.answer(system, turns)
        sent = len(system) + sum(len(m.text or "") for m in turns)
        output = ModelOutput.from_content(model=f"csp/{ORACLE_NAME}", content=text)
        # Sizes of the text exchanged (4 characters a token), as the oracle reports them everywhere; it costs nothing.
        output.usage = ModelUsage(input_tokens=sent // CHARS_PER_TOKEN, output_tokens=len(text) // CHARS_PER_TOKEN,
                                  total_tokens=(sent + len(text)) // CHARS_PER_TOKEN)
        return output
