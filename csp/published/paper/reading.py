"""Which texts the released evaluation hands its checker after a run, and its too-long rule.

Facts from the released scripts (benchmark/run_*_RoboSteer_test.py, the block after
`## Evaluation`, and generation_models.py), for a run of the CSP loop:

- Only the last TaskLLM response is evaluated (`response_list[-1]`).
- The *program text* is the output of `code_1_0.py` run again: the first code block of the last
  response if it has one, else the file the loop left from the first round (round 1's program),
  else there is no program and the program text is the last response itself.
- A program stopped at the time limit leaves the empty text (Blocksworld, BoxLift: `response = ""`)
  or the last response (BoxNet, BoxNet-v2, Gridworld: `except Exception: pass`).
- The too-long rule runs on the program text in every case: when its stdout plus stderr is more
  than the task's limit in tokens (`count_total_tokens`: tiktoken's encoding for
  `gpt-3.5-turbo`, cl100k_base, `> limit`), the text becomes `TOO_LONG`, and that message is
  what the checker then reads (and fails on: it holds no answer).
- BoxLift judges the program text only; the other four also judge the raw last response, and the
  instance is solved when either passes.

Deliberate differences: the recorded sandbox output of that round is read instead of running the
program again with `print(result)` appended (a program that defines `result` would print it once
more there); the sandbox's own time limit stands for the released 45 s (BoxLift 15 s); when no
program ran, the released count also adds the stderr of whichever program ran last in the whole
evaluation (possibly another instance's), which no single run can know, so the response is
counted alone. A text holding a tiktoken special token (`<|endoftext|>`) makes the released count
raise and the evaluation stop; the instance fails here as `published_crash`.
"""

from __future__ import annotations

from functools import cache
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from csp.published.paper import crash
from csp.tasks.base import Verdict

TOO_LONG = "The execution result from the generated code is too long to be displayed."
TOKEN_MODEL = "gpt-3.5-turbo"  # count_total_tokens' default model (its encoding is cl100k_base)

Source = Literal["program_output", "response_text", "too_long", "timeout"]


class PaperReading(BaseModel):
    """A task's released evaluation, as far as it chooses the texts its checker reads."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    script: str = Field(description="the released evaluation script these facts come from")
    judges_response: bool = Field(description="the raw last response is judged too; either passing solves it")
    token_limit: int = Field(gt=0, description="program stdout + stderr over this many tokens becomes TOO_LONG")
    on_timeout: Literal["empty", "response"] = Field(
        description="the program text when the program was stopped at the time limit")


class PaperText(BaseModel):
    """One text the released checker reads, and where it came from."""

    source: Source
    text: str
    tokens: int | None = Field(default=None, description="what the too-long rule counted, when it ran")


class TokenCrash(ValueError):
    """The released token count raises on this text (a tiktoken special token in it)."""


@cache
def _encoding() -> Any:
    # litellm points tiktoken at the encodings it bundles, so counting never downloads anything.
    import tiktoken
    from litellm.litellm_core_utils import default_encoding  # noqa: F401  (sets TIKTOKEN_CACHE_DIR)

    return tiktoken.encoding_for_model(TOKEN_MODEL)


def count_tokens(text: str) -> int:
    """Tokens as the released `count_total_tokens([text], [])` counts them; raises TokenCrash where it raises."""
    try:
        return len(_encoding().encode(text))
    except ValueError as exc:  # tiktoken refuses special tokens by default, as in the released call
        raise TokenCrash(str(exc).splitlines()[0]) from None


def _answer_rounds(trace: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The trace entries of TaskLLM responses that gave the method its answer, in round order."""
    return [step.get("data", {}) for step in trace if "answer_source" in step.get("data", {})]


def program_text(reading: PaperReading, pred: Any) -> PaperText:
    """The released evaluation's first text: the program's output (or its stand-in), after the too-long rule."""
    response = pred.get("response_text") or ""
    rounds = _answer_rounds(pred.get("trace") or [])
    execution: dict[str, Any] | None = None
    if rounds:
        execution = rounds[-1].get("execution") or (rounds[0].get("execution") if len(rounds) > 1 else None)
    elif pred.get("program_output") is not None:  # a method without rounds: its program's output stands
        execution = {"stdout": pred.get("program_output"), "stderr": "", "timed_out": False}
    if execution is None:
        text, counted, source = response, response, "response_text"
    elif execution.get("timed_out"):
        text = "" if reading.on_timeout == "empty" else response
        counted, source = text, "timeout"
    else:
        text = execution.get("stdout") or ""
        counted, source = text + (execution.get("stderr") or ""), "program_output"
    tokens = count_tokens(counted)
    if tokens > reading.token_limit:
        return PaperText(source="too_long", text=TOO_LONG, tokens=tokens)
    return PaperText(source=source, text=text, tokens=tokens)


def released_texts(reading: PaperReading, pred: Any) -> list[PaperText]:
    """Every text the released evaluation judges for this prediction, in its order."""
    texts = [program_text(reading, pred)]
    if reading.judges_response:
        texts.append(PaperText(source="response_text", text=pred.get("response_text") or ""))
    return texts


def released_verdict(reading: PaperReading, pred: Any, judge: Any) -> Verdict:
    """Solved when any released text passes `judge(text)`; else the first text's failure, saying which text it was."""
    try:
        texts = released_texts(reading, pred)
    except TokenCrash as exc:
        return crash(f"its token count raises: {exc}")
    first: Verdict | None = None
    for item in texts:
        verdict = judge(item.text)
        if verdict.valid:
            return verdict
        if item.source == "too_long":
            verdict = Verdict.fail("too_long", f"the program output has {item.tokens} tokens, over the released "
                                   f"limit of {reading.token_limit}: its checker reads {TOO_LONG!r} ({verdict.code})")
        first = first or verdict
    return first or Verdict.fail("no_answer", "the method produced no answer")
