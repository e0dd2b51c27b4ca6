"""A small folder in PlanBench's layout, written by the tests: two Blocksworld problems, answers in both
spellings, a back-prompting log, a log whose plans are in colour names, and a set csp refuses."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

DOMAIN = """(define (domain blocksworld-4ops)
  (:requirements :strips)
  (:predicates (clear ?x) (ontable ?x) (handempty) (holding ?x) (on ?x ?y))
  (:action pick-up
    :parameters (?ob)
    :precondition (and (clear ?ob) (ontable ?ob) (handempty))
    :effect (and (holding ?ob) (not (clear ?ob)) (not (ontable ?ob)) (not (handempty))))
  (:action put-down
    :parameters (?ob)
    :precondition (holding ?ob)
    :effect (and (clear ?ob) (handempty) (ontable ?ob) (not (holding ?ob))))
  (:action stack
    :parameters (?ob ?underob)
    :precondition (and (clear ?underob) (holding ?ob))
    :effect (and (handempty) (clear ?ob) (on ?ob ?underob) (not (clear ?underob)) (not (holding ?ob))))
  (:action unstack
    :parameters (?ob ?underob)
    :precondition (and (on ?ob ?underob) (clear ?ob) (handempty))
    :effect (and (holding ?ob) (clear ?underob) (not (on ?ob ?underob)) (not (clear ?ob)) (not (handempty)))))
"""
# instance-1: a on b, c on the table; the goal b on c (4 steps). instance-2: a and b on the table; a on b (2 steps).
PROBLEMS = {
    1: "(define (problem bw-1) (:domain blocksworld-4ops) (:objects a b c)\n"
       "(:init (handempty) (on a b) (ontable b) (ontable c) (clear a) (clear c))\n(:goal (and (on b c))))\n",
    2: "(define (problem bw-2) (:domain blocksworld-4ops) (:objects a b)\n"
       "(:init (handempty) (ontable a) (ontable b) (clear a) (clear b))\n(:goal (and (on a b))))\n",
}
CONFIG = """domain_name: bw
domain_file: bw/generated_domain.pddl
instance_dir: bw/generated_basic
instances_template: instance-{}.pddl
actions: {pick-up: "pick up the {}", put-down: "put down the {}", stack: "stack the {} on top of the {}",
          unstack: "unstack the {} from on top of the {}"}
encoded_objects: {a: red block, b: blue block, c: orange block}
"""
PLAN_1 = ["(unstack a b)", "(put-down a)", "(pick-up b)", "(stack b c)"]
# One natural-language sentence per action, with a list marker, markdown and a trailing full stop.
WORDS_1 = ("Here is my plan:\n1. Unstack the red block from on top of the blue block.\n2. put down the red block\n"
           "3. Pick up the blue block\n4. **Stack the blue block on top of the orange block.**\n[PLAN END]")


def _result(engine: str, task: str, records: list[dict]) -> dict:
    return {"task": task, "prompt_type": "oneshot", "domain": "bw", "engine": engine, "instances": records}


FILES = {
    # newer spelling: plans as text, the verdict as llm_correct (bool or string)
    "bw/model-x/task_1_plan_generation.json": _result("model-x", "task_1_plan_generation", [
        {"instance_id": 1, "llm_raw_response": WORDS_1, "extracted_llm_plan": "\n".join(PLAN_1) + "\n",
         "llm_correct": "True", "ground_truth_plan": "\n".join(PLAN_1) + "\n; cost = 4 (unit cost)\n"},
        # picking up names two blocks: csp does not guess which is meant, PlanBench's translation did
        {"instance_id": 2, "llm_raw_response": "pick up the red block from on top of the blue block\nstack the red "
         "block on top of the blue block", "extracted_llm_plan": "(pick-up a)\n(stack a b)\n", "llm_correct": True,
         "ground_truth_plan": ["(pick-up a)", "(stack a b)"]},
    ]),
    # older spelling: plans as lists, the verdict as correct; PDDL-style raw answers
    "bw/model-y/task_1_plan_generation_pddl.json": _result("model-y", "t1", [
        {"instance_id": 1, "llm_raw_response": "[QUERY PLAN]\n" + "\n".join(PLAN_1) + "\n[PLAN_END]\n",
         "extracted_llm_plan": PLAN_1, "correct": True},
        # a label that is wrong on purpose: csp must call this a legality disagreement
        {"instance_id": 2, "llm_raw_response": "(stack a b)", "extracted_llm_plan": ["(stack a b)"], "correct": "True"},
        {"instance_id": 9, "llm_raw_response": "(pick-up a)", "extracted_llm_plan": ["(pick-up a)"], "correct": False},
        {"instance_id": 2, "query": "no answer stored"},
    ]),
    "bw/model-z/task_1_plan_generation_backprompting.json": _result("model-z", "task_1_plan_generation", [
        {"instance_id": 1, "llm_raw_response": WORDS_1, "extracted_llm_plan": "(unstack red blue)\n(put-down red)\n",
         "llm_correct": True}]),
    "bw/model-v/task_1_plan_generation.json": _result("model-v", "task_1_plan_generation", [
        {"instance_id": 1, "query": "the prompt alone: this file stores no answer"}]),
    "bw/model-w/task_1_plan_generation.json": _result("model-w", "task_1_plan_generation", [
        {"instance_id": i, "llm_raw_response": "", "extracted_llm_plan": "(pick-up red)\n(stack red blue)\n",
         "llm_correct": True} for i in (1, 2)]),
}


def write_planbench(root: Path) -> Path:
    """The folder; returns it."""
    (root / "configs").mkdir(parents=True)
    (root / "configs" / "bw.yaml").write_text(CONFIG)
    (root / "instances" / "bw" / "generated_basic").mkdir(parents=True)
    (root / "instances" / "bw" / "generated_domain.pddl").write_text(DOMAIN)
    for number, text in PROBLEMS.items():
        (root / "instances" / "bw" / "generated_basic" / f"instance-{number}.pddl").write_text(text)
    (root / "configs" / "derived.yaml").write_text(CONFIG.replace("bw/", "derived/").replace("domain_name: bw",
                                                                                             "domain_name: derived"))
    (root / "instances" / "derived" / "generated_basic").mkdir(parents=True)
    (root / "instances" / "derived" / "generated_domain.pddl").write_text(
        DOMAIN.replace("(:requirements :strips)", "(:requirements :strips :derived-predicates)"))
    (root / "instances" / "derived" / "generated_basic" / "instance-1.pddl").write_text(PROBLEMS[1])
    for rel, data in FILES.items():
        path = root / "results" / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(data))
    return root


def _env(mp: pytest.MonkeyPatch, base: Path) -> None:
    mp.setenv("CSP_TASKS_DIR", str(base / "tasks"))
    mp.setenv("CSP_CONF_DIR", str(base / "conf"))


@pytest.fixture(scope="session")
def _imported_once(tmp_path_factory):
    """The folder imported once for the session (the families' references cost a Fast Downward run each)."""
    import contextlib
    import io

    from csp.cli import tasks as cli

    base = tmp_path_factory.mktemp("planbench")
    root = write_planbench(base / "planbench")
    with pytest.MonkeyPatch.context() as mp:
        _env(mp, base)
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            code = cli.main(["import-planbench", str(root), "--runs", str(base / "runs"), "--budget", "1"])
    return root, base / "runs", out.getvalue(), code, base


@pytest.fixture(scope="module")
def imported(_imported_once):
    """(the folder, the runs folder, the command's output, its exit code, the base folder), with the module's
    commands pointed at the imported families."""
    with pytest.MonkeyPatch.context() as mp:
        _env(mp, _imported_once[4])
        yield _imported_once
