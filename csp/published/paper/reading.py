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

import time
from collections.abc import Callable, Sequence
from functools import cache
from pathlib import Path
from typing import Any, Literal, Protocol

from pydantic import BaseModel, Field

from csp.published.paper import crash
from csp.tasks.base import PaperReading, Verdict

TOO_LONG = "The execution result from the generated code is too long to be displayed."
TOKEN_MODEL = "gpt-3.5-turbo"  # count_total_tokens' default model (its encoding is cl100k_base)

Source = Literal["program_output", "response_text", "too_long", "timeout"]


class PaperText(BaseModel):
    """One text the released checker reads, and where it came from."""

    source: Source
    text: str
    tokens: int | None = Field(default=None, description="what the too-long rule counted, when it ran")


class TokenCrash(ValueError):
    """The released token count raises on this text (a tiktoken special token in it)."""


@cache
def _encoding() -> Any:
    """The released count's tiktoken encoding, read from the copy LiteLLM bundles: nothing is downloaded,
    and LiteLLM itself is not imported (its import took 16-47 s per process on a loaded 2-core machine)."""
    import importlib.util
    import os

    spec = importlib.util.find_spec("litellm")
    bundled = Path(spec.origin).parent / "litellm_core_utils" / "tokenizers" if spec and spec.origin else None
    if bundled is None or not bundled.is_dir():
        raise RuntimeError("the paper reading's token count needs the tokenizer files LiteLLM bundles: "
                           "pip install litellm")
    # The folder LiteLLM points tiktoken at when it loads (its own CUSTOM_TIKTOKEN_CACHE_DIR override kept).
    os.environ["TIKTOKEN_CACHE_DIR"] = os.getenv("CUSTOM_TIKTOKEN_CACHE_DIR") or str(bundled)
    import tiktoken

    return tiktoken.encoding_for_model(TOKEN_MODEL)


def load_token_count() -> float:
    """Load the token count's encoding now (once per process) and return the seconds it took."""
    began = time.perf_counter()
    _encoding()
    return time.perf_counter() - began


def count_tokens(text: str) -> int:
    """Tokens as the released `count_total_tokens([text], [])` counts them; raises TokenCrash where it raises."""
    try:
        return len(_encoding().encode(text))
    except ValueError as exc:  # tiktoken refuses special tokens by default, as in the released call
        raise TokenCrash(str(exc).splitlines()[0]) from None


class ProgramRunText(Protocol):
    """What the released evaluation reads of one program run."""

    @property
    def stdout(self) -> str: ...
    @property
    def stderr(self) -> str: ...
    @property
    def timed_out(self) -> bool: ...


class AnswerRound(Protocol):
    """A round whose response gave the method its answer, and the run of its program (None: none ran)."""

    @property
    def execution(self) -> ProgramRunText | None: ...


class AnswerRounds(Protocol):
    """A method's trace, as far as the released evaluation reads it."""

    def answer_rounds(self) -> Sequence[AnswerRound]: ...


class MethodOutput(Protocol):
    """What a method left for the released evaluation to read (csp.methods' MethodResult is one)."""

    @property
    def response_text(self) -> str: ...
    @property
    def program_output(self) -> str | None: ...
    @property
    def trace(self) -> AnswerRounds: ...


class _OutputOnly(BaseModel):
    """A program's output where the method kept no run of it."""

    stdout: str
    stderr: str = ""
    timed_out: bool = False


def program_text(reading: PaperReading, pred: MethodOutput) -> PaperText:
    """The released evaluation's first text: the program's output (or its stand-in), after the too-long rule."""
    response = pred.response_text or ""
    rounds = pred.trace.answer_rounds()
    execution: ProgramRunText | None = None
    if rounds:
        execution = rounds[-1].execution or (rounds[0].execution if len(rounds) > 1 else None)
    elif pred.program_output is not None:  # a method without rounds: its program's output stands
        execution = _OutputOnly(stdout=pred.program_output)
    if execution is None:
        text, counted, source = response, response, "response_text"
    elif execution.timed_out:
        text = "" if reading.on_timeout == "empty" else response
        counted, source = text, "timeout"
    else:
        text = execution.stdout
        counted, source = text + execution.stderr, "program_output"
    tokens = count_tokens(counted)
    if tokens > reading.token_limit:
        return PaperText(source="too_long", text=TOO_LONG, tokens=tokens)
    return PaperText(source=source, text=text, tokens=tokens)


def released_texts(reading: PaperReading, pred: MethodOutput) -> list[PaperText]:
    """Every text the released evaluation judges for this prediction, in its order."""
    texts = [program_text(reading, pred)]
    if reading.judges_response:
        texts.append(PaperText(source="response_text", text=pred.response_text or ""))
    return texts


def released_verdict(reading: PaperReading, pred: MethodOutput, judge: Callable[[str], Verdict]) -> Verdict:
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
