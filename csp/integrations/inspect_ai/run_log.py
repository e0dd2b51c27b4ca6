"""A `python -m csp` run folder as an inspect log, so `inspect view` shows runs made by csp's own runner too.

Each instance is a sample: its prompt, every LM call of its transcript (role and model named), the answer, and
the same strict and paper score the bridge's scorer gives. An instance whose last attempt met an
infrastructure fault is an errored sample without a score, as inspect records a failed sample.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable
from pathlib import Path

from inspect_ai.log import (
    EvalConfig,
    EvalDataset,
    EvalError,
    EvalLog,
    EvalMetric,
    EvalResults,
    EvalSample,
    EvalScore,
    EvalSpec,
    EvalStats,
    write_eval_log,
)
from inspect_ai.model import ChatMessage, ChatMessageAssistant, ChatMessageUser, ModelOutput, ModelUsage

from csp.integrations.inspect_ai.scorer import verdict_score
from csp.provenance import assignment
from csp.run.results import RESULTS_FILE, ResultRecord, ResultsFile
from csp.run.transcript import InstanceTranscript, LMCall

SCORER = "csp_scorer"


def _call_text(call: LMCall) -> str:
    outputs = call.outputs or []
    first = outputs[0] if isinstance(outputs, list) and outputs else outputs
    if isinstance(first, dict):
        first = first.get("text") or first.get("content") or ""
    return str(first or "")


def _messages(transcript: InstanceTranscript | None, prompt: str) -> list[ChatMessage]:
    """The question, then each LM call's reply as the role that made it."""
    messages: list[ChatMessage] = [ChatMessageUser(content=prompt)]
    for call in transcript.calls if transcript else []:
        messages.append(ChatMessageAssistant(content=f"[{call.role}] {_call_text(call)}", model=call.model))
    return messages


def _sample(record: ResultRecord, transcript: InstanceTranscript | None) -> EvalSample:
    prompt = transcript.prompt if transcript else ""
    answer = (transcript.answer if transcript else None) or ""
    sample = EvalSample(id=record.instance_id, epoch=1, input=prompt, target="",
                        messages=_messages(transcript, prompt),
                        output=ModelOutput.from_content(model=record.model, content=answer),
                        metadata={"task": record.task, "split": record.split, "tier": record.tier,
                                  "rounds": record.rounds, "stop_reason": record.stop_reason,
                                  "lm_calls": record.lm_calls, "cost_usd": record.cost_usd})
    if record.evaluated:
        sample.scores = {SCORER: verdict_score(record.strict, record.paper, answer, record.tier)}
    elif record.fault is not None:  # an infrastructure fault is no verdict: the sample failed to run
        message = f"{record.fault.kind} fault ({record.fault.reason}): {record.fault.message}"
        sample.error = EvalError(message=message, traceback=message, traceback_ansi=message)
    return sample


def _metrics(records: list[ResultRecord], passed: Callable[[ResultRecord], bool]) -> dict[str, EvalMetric]:
    """Accuracy and its standard error, overall and per tier, named as the bridge's scorer names them."""

    def pair(group: list[ResultRecord], prefix: str) -> dict[str, EvalMetric]:
        values = [1.0 if passed(r) else 0.0 for r in group]
        err = statistics.stdev(values) / len(values) ** 0.5 if len(values) > 1 else 0.0
        return {f"{prefix}accuracy": EvalMetric(name=f"{prefix}accuracy", value=statistics.mean(values)),
                f"{prefix}stderr": EvalMetric(name=f"{prefix}stderr", value=err)}

    out = pair(records, "") if records else {}
    for tier in sorted({r.tier for r in records}):
        out.update(pair([r for r in records if r.tier == tier], f"grouped_tier{tier}_"))
    return out


def run_log(folder: Path) -> EvalLog:
    """The inspect log of one csp run folder."""
    records = ResultsFile(folder / RESULTS_FILE).read()
    if not records:
        raise ValueError(f"no results in {folder} (no {RESULTS_FILE} with results)")
    transcripts = {}
    for record in records:
        path = folder / "transcripts" / f"{record.instance_id}.json"
        if path.is_file():
            transcripts[record.instance_id] = InstanceTranscript.model_validate_json(path.read_text())
    first = records[0]
    evaluated = [r for r in records if r.evaluated]
    finished = sorted(r.finished_at for r in records if r.finished_at is not None)
    created = (finished[0] if finished else None)
    model = "csp/oracle" if first.is_oracle else assignment(first.roles)
    spec = EvalSpec(created=created.isoformat() if created else "", task=f"csp/{first.task}",
                    dataset=EvalDataset(name=f"{first.task}/{first.split}", samples=len(records)),
                    model=model, config=EvalConfig(),
                    metadata={"source": "python -m csp", "run_folder": folder.name, "method_label": first.method_label,
                              "roles": {k: v.model_dump() for k, v in first.roles.items()}, "split": first.split,
                              "variant": first.variant, "benchmark_version": first.benchmark_version,
                              "instances_hash": first.instances_hash, "isolation": first.isolation,
                              "is_oracle": first.is_oracle})
    results = EvalResults(total_samples=len(records), completed_samples=len(evaluated),
                          scores=[EvalScore(name=name, scorer=SCORER, metrics=_metrics(evaluated, passed))
                                  for name, passed in (("strict", lambda r: r.success_strict),
                                                       ("paper", lambda r: r.success_paper))])
    usage = ModelUsage(input_tokens=sum(r.tokens_in for r in records), output_tokens=sum(r.tokens_out for r in records),
                       total_tokens=sum(r.tokens_in + r.tokens_out for r in records),
                       total_cost=sum(r.cost_usd for r in records))
    stats = EvalStats(started_at=spec.created, completed_at=finished[-1].isoformat() if finished else "",
                      model_usage={model: usage})
    return EvalLog(eval=spec, status="success", results=results, stats=stats,
                   samples=[_sample(r, transcripts.get(r.instance_id)) for r in records])


def write_run_log(folder: Path, log_dir: Path) -> Path:
    """Write the folder's log as `<log_dir>/<folder name>_<task>.eval`; returns its path."""
    log = run_log(folder)
    log_dir.mkdir(parents=True, exist_ok=True)
    path = log_dir / f"{folder.name}_{log.eval.task.replace('/', '-')}.eval"
    write_eval_log(log, str(path))
    return path
