"""PlanBench's folder layout (Valmeekam et al., `llm_planning_analysis/`) read into typed models.

`configs/<set>.yaml` describes a set (its domain and instance folders, the words its prompts use for
actions and objects); `instances/...` holds the PDDL; `results/<set>/<model>/<prompt file>.json` the
answers of hosted models with VAL's verdict. Result files come in two spellings: older ones store the
extracted plan as a list and the verdict as `correct`, newer ones a newline-separated text and
`llm_correct`; verdicts are bools or the strings "True"/"False". Both are read into one model here,
so nothing downstream sees the difference.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, Field

from csp.errors import UsageError

# Logs whose stored plan is not the one VAL judged: back-prompting and state-tracking keep the plan
# before its translation (in the prompt's own words), so comparing it with VAL's label says nothing.
_NOT_VAL_PLAN = re.compile(r"back_?prompt|state_?tracking|verification|self_?critique", re.I)


class SetConfig(BaseModel):
    """What a set's config states: where its PDDL is and the words its prompts give actions and objects."""

    name: str
    domain_name: str
    domain_file: str
    instance_dir: str
    instances_template: str = "instance-{}.pddl"
    actions: dict[str, str] = Field(default_factory=dict, description="PDDL action -> its words, `{}` per object")
    encoded_objects: dict[str, str] = Field(default_factory=dict, description="PDDL object (or its letter) -> words")


class RecordedAnswer(BaseModel):
    """One instance's answer in a result file, in one spelling whatever the file's."""

    instance: int = Field(description="the N of instance-N.pddl")
    raw: str | None = Field(description="the model's whole response (llm_raw_response); None when not stored")
    extracted: list[str] | None = Field(description="PlanBench's translation into PDDL actions, one per item")
    label: bool | None = Field(description="VAL's verdict on the extracted plan; None when not stored")
    ground_truth: list[str] | None = Field(default=None, description="PlanBench's own plan for the instance")


class ResultFile(BaseModel):
    """One result file: the set, the model as the file names it, the prompt file, its answers."""

    path: Path
    set: str
    model: str
    prompt: str = Field(description="the result file's name without .json, e.g. task_1_plan_generation_zero_shot")
    answers: list[RecordedAnswer]
    plan_is_what_val_judged: bool = True
    why_not: str = ""


class PlanbenchSet(BaseModel):
    """A set found in the folder: its config and where its domain and problems are."""

    config: SetConfig
    domain: Path
    problems: Path


def _label(value: Any) -> bool | None:
    if isinstance(value, bool):
        return value
    if isinstance(value, str) and value.strip().lower() in {"true", "false"}:
        return value.strip().lower() == "true"
    return None


def _plan_lines(value: Any) -> list[str] | None:
    if value is None:
        return None
    items = value if isinstance(value, list) else str(value).splitlines()
    # a PDDL plan file's comments (Fast Downward's "; cost = 24 (unit cost)") are not actions
    return [str(x).strip() for x in items if str(x).strip() and not str(x).strip().startswith(";")]


def read_config(path: Path) -> SetConfig:
    """A set's config, with one-line errors."""
    try:
        data = yaml.safe_load(path.read_text())
        return SetConfig.model_validate({"name": path.stem, **{k: v for k, v in data.items() if k in SetConfig.model_fields}})
    except (OSError, yaml.YAMLError, ValueError, AttributeError) as exc:
        raise UsageError(f"unreadable PlanBench config {path}: {str(exc).splitlines()[0]}") from None


def find_sets(root: Path) -> list[PlanbenchSet]:
    """Every set of the folder with a config, a domain file and a problem folder."""
    if not (root / "configs").is_dir():
        raise UsageError(f"{root}: not a folder in PlanBench's layout (no configs/ beside instances/ and results/)")
    found = []
    for path in sorted((root / "configs").glob("*.yaml")):
        config = read_config(path)
        domain, problems = root / "instances" / config.domain_file, root / "instances" / config.instance_dir
        if domain.is_file() and problems.is_dir():
            found.append(PlanbenchSet(config=config, domain=domain, problems=problems))
    return found


def read_result_file(path: Path, set_name: str) -> ResultFile:
    """A result file in either spelling; UsageError (one line) when it is not one."""
    try:
        data = json.loads(path.read_text())
        records = data["instances"]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise UsageError(f"{path}: not a PlanBench result file ({type(exc).__name__}: {exc})") from None
    answers = []
    for item in records:
        if not isinstance(item, dict) or "instance_id" not in item:
            continue
        label = item.get("llm_correct", item.get("correct"))
        answers.append(RecordedAnswer(instance=int(item["instance_id"]), raw=item.get("llm_raw_response"),
                                      extracted=_plan_lines(item.get("extracted_llm_plan")), label=_label(label),
                                      ground_truth=_plan_lines(item.get("ground_truth_plan"))))
    kind = " ".join(str(data.get(k, "")) for k in ("task", "prompt_type")) + " " + path.stem
    not_val = _NOT_VAL_PLAN.search(kind)
    return ResultFile(path=path, set=set_name, model=str(data.get("engine") or path.parent.name), prompt=path.stem,
                      answers=answers, plan_is_what_val_judged=not_val is None,
                      why_not="" if not_val is None else f"a {not_val.group(0)} log stores the plan before its "
                      "translation into PDDL, not the plan VAL judged")


def result_files(root: Path, set_name: str) -> list[Path]:
    """The set's result files, sorted."""
    return sorted((root / "results" / set_name).glob("*/*.json"))
