"""Prompt optimisation plumbing: the validator as metric, compile/save/reload, calls counted, disjoint splits."""

import json
import subprocess
import sys
from pathlib import Path

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter

from csp.lm import ModelConfig, build_lm
from csp.methods import build_method
from csp.optimize import examples, feedback_metric, success_metric
from csp.provenance import ProgramProvenance
from csp.tasks.base import get_task, task_names
from csp.tasks.store import frozen_content_keys, load_instances, load_spec

ROOT = Path(__file__).resolve().parents[2]
TASK = get_task("gridworld")
INSTANCE = load_instances("gridworld")[0]


@pytest.mark.parametrize("answer", [INSTANCE.reference.answer, '["C1,1"]', "no plan", ""])
def test_metrics_agree_with_the_validator_and_feedback_is_its_message(answer):
    [example] = examples(TASK, [INSTANCE])
    verdict = TASK.check(INSTANCE, answer)
    pred = dspy.Prediction(answer=answer)
    assert success_metric(TASK)(example, pred) is verdict.valid
    scored = feedback_metric(TASK)(example, pred)
    assert scored.score == float(verdict.valid)
    assert scored.feedback == ("The plan is valid." if verdict.valid else f"{verdict.code}: {verdict.message}")


def test_bootstrap_with_the_oracle_compiles_saves_and_reloads_to_the_same_answers(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "csp.optimize", "+task=gridworld", "model=oracle",
                           "optimizer=bootstrap", "train_per_tier=1", "dev_per_tier=1", "tiers=[1,2]",
                           "runner.concurrency=2", f"hydra.run.dir={tmp_path}"],
                          cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    report = json.loads((tmp_path / "optimize.json").read_text())
    assert report["is_oracle"] and report["dev_after"] == 1.0 and len(report["dev"]) == 2
    assert "oracle" in (tmp_path / "optimize.md").read_text()
    # The oracle's calls are counted (each role, each phase) and cost nothing.
    usage = report["usage"]
    assert report["status"] == "finished" and usage["total"]["calls"] > 0 and usage["total"]["cost_usd"] == 0
    assert set(usage["by_role"]) == {"task", "check", "steer"}
    assert set(usage["by_phase"]) == {"dev_before", "bootstrapping", "dev_after"}
    assert proc.stderr.index("estimate: bootstrap") < proc.stderr.index("optimising csp on gridworld")
    saved = json.loads((tmp_path / "program.json").read_text())
    assert saved["task_llm"]["demos"], "bootstrap kept no demonstrations"
    provenance = ProgramProvenance.model_validate(saved["provenance"])
    assert (provenance.task, provenance.split, provenance.optimizer, provenance.method) == \
        ("gridworld", "train", "bootstrap", "csp")
    assert provenance.oracle_roles == ["task", "check", "steer"] and provenance.train_ids == report["train"]
    assert provenance.created.tzinfo is not None and report["roles"]["check"]["oracle"]
    # Reload through the same path a later run uses (method.program=PATH) and answer the dev set again.
    config = {"name": "csp", "kind": "csp", "program": str(tmp_path / "program.json")}
    program = build_method(config, TASK)
    assert len(program.task_llm.demos) == len(saved["task_llm"]["demos"])
    dev = {i.id: i for i in load_instances("gridworld", "dev", per_tier=1)}
    lm = build_lm(ModelConfig(id="oracle", provider="oracle", name="oracle"), task=TASK, instances=list(dev.values()))
    with dspy.context(lm=lm, adapter=ChatAdapter()):
        for row in report["after"]:
            inst = dev[row["instance_id"]]
            assert program(question=TASK.prompt(inst), problem=inst).answer == row["answer"]


def test_a_run_can_load_a_compiled_program_and_says_so(tmp_path):
    program = build_method({"name": "csp", "kind": "csp"}, TASK)
    program.save(str(tmp_path / "program.json"))  # saved by hand: no provenance, allowed in an oracle run
    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "csp", "+task=gridworld", "model=oracle", "n=1",
                           f"method.program={tmp_path / 'program.json'}", f"hydra.run.dir={out}",
                           "runner.progress=false"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    summary = (out / "summary.md").read_text()
    assert str(tmp_path / "program.json") in summary and "provenance not recorded" in summary
    assert "Method: `csp[program=unknown@" in summary


@pytest.mark.parametrize("task_name", task_names())
def test_train_and_dev_never_repeat_a_test_instance(task_name):
    task = get_task(task_name)
    test_keys = frozen_content_keys(task, load_spec(task_name))
    train = load_instances(task_name, "train", per_tier=1)
    assert train and not {i.content_key() for i in train} & test_keys
    assert all(i.id.startswith("train_") for i in train)


def test_dev_never_repeats_a_train_instance():
    train = {i.content_key() for i in load_instances("boxnet", "train")}
    dev = load_instances("boxnet", "dev")
    assert dev and not {i.content_key() for i in dev} & train
