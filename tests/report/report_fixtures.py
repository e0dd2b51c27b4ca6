"""Hand-written run folders with known numbers, for the report tests."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

from csp.faults import Fault
from csp.run.results import ResultRecord, ResultsFile
from csp.tasks.base import Verdict


@dataclass
class Inst:
    """One fixture instance: the facts a report aggregates."""

    id: str
    tier: int
    strict: bool
    paper: bool
    ratio: float | None = None
    tokens_in: int = 0
    tokens_out: int = 0
    cost: float = 0.0
    error: str | None = None
    fault: Fault | None = None  # ends the instance as the runner does: both verdicts fail by the fault's reason


def verdict(ok: bool, ratio: float | None) -> Verdict:
    if ok:
        return Verdict.ok(**({"ratio": ratio} if ratio is not None else {}))
    return Verdict.fail("goal_not_reached", "the last state is not the goal", step=3)


def write_run(folder: Path, *, task: str, method: str, model: str, insts: list[Inst], max_rounds: int = 3,
              is_oracle: bool = False, transcripts: dict[str, dict] | None = None, model_cfg: dict | None = None,
              method_cfg: dict | None = None, record: dict | None = None) -> Path:
    """A run folder as `python -m csp` writes it: results.jsonl, .hydra/config.yaml, transcripts/.

    By default the lines are in the older format (no roles, no method label), which the report derives
    from the config; `record` adds fields of the newer format, `model_cfg`/`method_cfg` config keys.
    """
    results = ResultsFile(folder / "results.jsonl")
    for inst in insts:
        strict, paper = verdict(inst.strict, inst.ratio), verdict(inst.paper, inst.ratio)
        if inst.fault is not None:
            strict = paper = Verdict.fail(inst.fault.reason, inst.fault.message)
        results.append(ResultRecord(**{
            "instance_id": inst.id, "task": task, "tier": inst.tier, "split": "test", "method": method, "model": model,
            "is_oracle": is_oracle, "strict": strict, "paper": paper,
            "success_strict": inst.strict, "success_paper": inst.paper, "ratio": inst.ratio if inst.strict else None,
            "rounds": 1, "stop_reason": "returned", "lm_calls": 3, "tokens_in": inst.tokens_in,
            "tokens_out": inst.tokens_out, "cost_usd": inst.cost,
            "error": inst.fault.message if inst.fault else inst.error, "fault": inst.fault, **(record or {})}))
    (folder / ".hydra").mkdir(parents=True, exist_ok=True)
    config = {"task": {"name": task},
              "model": {"id": model, "provider": "oracle" if is_oracle else "litellm", **(model_cfg or {})},
              "method": {"name": method, "kind": method, **({"max_rounds": max_rounds} if method == "csp" else {}),
                         **(method_cfg or {})},
              "split": "test"}
    (folder / ".hydra" / "config.yaml").write_text(yaml.safe_dump(config))
    for instance_id, transcript in (transcripts or {}).items():
        (folder / "transcripts").mkdir(exist_ok=True)
        (folder / "transcripts" / f"{instance_id}.json").write_text(json.dumps(transcript))
    return folder


# Run A: gridworld · csp · gpt4o (strict 2/4, paper 3/4, ratios 1.0 and 1.5, 810 tokens, $0.07).
GRID_CSP = [
    Inst("t1_00", 1, True, True, 1.0, 100, 50, 0.01),
    Inst("t1_01", 1, False, True, None, 200, 20, 0.02),
    Inst("t2_00", 2, True, True, 1.5, 300, 30, 0.03),
    Inst("t2_01", 2, False, False, None, 100, 10, 0.01, error="RateLimitError: too many requests"),
]
# Run B: gridworld · code_answer · gpt4o (strict 1/3, paper 2/3).
GRID_CODE = [
    Inst("t1_00", 1, True, True, 1.0, 50, 50),
    Inst("t1_01", 1, False, True),
    Inst("t2_00", 2, False, False),
]
# Run C: blocksworld · csp · gpt4o (strict 2/2, ratios 1.0 and 2.0).
BW_CSP = [Inst("t1_00", 1, True, True, 1.0), Inst("t1_01", 1, True, True, 2.0)]
# Run D: blocksworld · csp · oracle (1/2): must never be counted with gpt4o.
BW_ORACLE = [Inst("t1_00", 1, True, True, 1.0), Inst("t1_01", 1, False, False)]

TRANSCRIPT = {
    "instance_id": "t1_01", "task": "gridworld", "method": "csp", "model": "gpt4o", "is_oracle": False,
    "strict": {"valid": False, "code": "goal_not_reached", "message": "goal C1,4 not visited"},
    "paper": {"valid": True, "code": "ok"},
    "prompt": "Move the robot <script>alert(1)</script> to the goal & stop.",
    "answer": "[[0, 0], [1, 0]]", "program_output": "[[0, 0], [1, 0]]", "response_text": "text",
    "trace": [
        {"kind": "task_llm", "round": 0, "data": {"guidance": "", "reasoning": "search it", "program": "print(1 < 2)",
                                                   "execution": {"stdout": "PLANNED-OUTPUT-1", "stderr": "",
                                                                 "exit_code": 0, "timed_out": False, "wall_s": 0.2},
                                                   "answer_source": "program_output"}},
        {"kind": "check_llm", "round": 0, "data": {"attempt": 0, "program": "print('Correct')",
                                                    "execution": {"stdout": "CHECKER-SAYS-WRONG", "stderr": "",
                                                                  "exit_code": 0, "timed_out": False, "wall_s": 0.1}}},
        {"kind": "complexity", "round": 0, "data": {"score": 3.5, "threshold": 2, "scorer": "ast", "complex_enough": True,
                                                     "summary": "searches with a queue"}},
        {"kind": "steer_llm", "round": 0, "data": {"decision": "continue", "guidance": "STEER-GUIDANCE-1"}},
        {"kind": "task_llm", "round": 1, "data": {"guidance": "STEER-GUIDANCE-1", "program": "print(2)",
                                                   "execution": None, "answer_source": "response_text"}},
    ],
}


@pytest.fixture
def runs_dir(tmp_path: Path) -> Path:
    return make_runs(tmp_path / "runs")


def make_runs(root: Path) -> Path:
    """A folder of four runs (three LLM, one oracle), like a multirun folder."""
    write_run(root / "A", task="gridworld", method="csp", model="gpt4o", insts=GRID_CSP,
              transcripts={"t1_01": TRANSCRIPT})
    write_run(root / "B", task="gridworld", method="code_answer", model="gpt4o", insts=GRID_CODE)
    write_run(root / "C", task="blocksworld", method="csp", model="gpt4o", insts=BW_CSP)
    write_run(root / "D", task="blocksworld", method="csp", model="oracle", insts=BW_ORACLE, is_oracle=True)
    return root


def markdown_table(text: str, title: str) -> list[dict[str, str]]:
    """The rows of the markdown table under the bold `title` line, as dicts keyed by header."""
    lines = text.splitlines()
    start = lines.index(f"**{title}**") + 2
    header = [c.strip() for c in lines[start].strip("|").split("|")]
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append(dict(zip(header, (c.strip() for c in line.strip("|").split("|")), strict=True)))
    return rows
