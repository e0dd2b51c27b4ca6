"""Every method runs end to end with the oracle on a PDDL family, plain and mystery, and with the raw PDDL
in the prompt; the step-wise methods replay the reference through the applicable ground actions."""

from pathlib import Path

import pytest
import yaml

from csp.lm import ModelConfig
from csp.run.evaluation import Evaluation
from csp.run.settings import RunSettings

CONF = Path(__file__).resolve().parents[2] / "conf"


def method_config(name: str) -> dict:
    data = yaml.safe_load((CONF / "method" / f"{name}.yaml").read_text())
    for parent in [d for d in data.pop("defaults", []) if d != "_self_"]:
        data = {**method_config(parent), **data}
    return data


def evaluate(method: str, out: Path, variant: str = "plain", **task_options):
    settings = RunSettings(task={"name": "pddl_hanoi", **task_options},
                           model=ModelConfig(id="oracle", provider="oracle", name="oracle"),
                           method=method_config(method), n=1, variant=variant,
                           runner={"progress": False, "concurrency": 1})
    return Evaluation(settings, out, echo=lambda _m: None).run()


@pytest.mark.parametrize("method", ["csp", "only_question", "code_answer", "code_interpreter", "saycan", "hmas2"])
def test_every_method_solves_a_pddl_instance_with_the_oracle(method, tmp_path):
    records = evaluate(method, tmp_path)
    assert len(records) == 1 and records[0].error is None and records[0].success_strict, records[0].strict
    assert records[0].ratio == 1.0


def test_mystery_and_raw_pddl_prompts_run_and_are_labelled(tmp_path):
    mystery = evaluate("csp", tmp_path / "m", variant="mystery")
    assert mystery[0].success_strict and mystery[0].variant == "mystery"
    raw = evaluate("only_question", tmp_path / "r", pddl_in_prompt=True)
    assert raw[0].success_strict and raw[0].extra["task_options"] == {"pddl_in_prompt": True}
    transcript = next((tmp_path / "r").rglob("transcripts/*.json")).read_text()
    assert "(:action move" in transcript
