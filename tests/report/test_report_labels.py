"""Labels are the truth in the report: an oracle role keeps a run out of the LLM tables, method variants
and role assignments are never pooled, and older results files get the same labels from their config."""

from __future__ import annotations

import csv
from pathlib import Path

from report_fixtures import Inst, markdown_table, write_run

from csp.report.build import write_report
from csp.run.results import ResultRecord

TWO = [Inst("t1_00", 1, True, True, 1.0), Inst("t1_01", 1, True, True, 1.0)]
ONE_OF_TWO = [Inst("t1_00", 1, True, True, 1.0), Inst("t1_01", 1, False, False)]
LLM_TABLE = "Average success % per model, strict scoring"


def report(root: Path) -> str:
    write_report([root], root.parent / "out", draw_plans=False)
    return (root.parent / "out" / "report.md").read_text()


def llm_part(text: str) -> str:
    return text.split("## Oracle runs")[0].split("## LLM results")[1]


def test_an_old_run_with_oracle_roles_behind_a_real_main_model_is_an_oracle_run(tmp_path: Path) -> None:
    # Written before roles were recorded: is_oracle false, the oracle roles only in the config.
    write_run(tmp_path / "m" / "real", task="gridworld", method="csp", model="gpt4o", insts=ONE_OF_TWO)
    write_run(tmp_path / "m" / "local", task="gridworld", method="csp", model="local", insts=TWO,
              model_cfg={"task": "oracle", "check": "oracle", "steer": "oracle"})
    write_run(tmp_path / "m" / "claude", task="gridworld", method="csp", model="claude", insts=TWO,
              model_cfg={"check": "oracle"})
    text = report(tmp_path / "m")
    models = {r["model"] for r in markdown_table(llm_part(text), LLM_TABLE)}
    assert models == {"gpt4o"}
    oracle = text.split("## Oracle runs")[1]
    assert "### Model oracle (oracle" in oracle  # every role was the oracle: the main model `local` is not named
    assert "### Model task=claude, check=oracle, steer=claude (oracle" in oracle
    assert "task=claude, check=oracle, steer=claude: oracle as check" in oracle
    rows = {r["run"]: r for r in csv.DictReader(open(tmp_path / "out" / "runs.csv"))}
    assert rows["claude"]["is_oracle"] == "True" and rows["claude"]["oracle_roles"] == "check"
    assert rows["real"]["is_oracle"] == "False" and rows["real"]["oracle_roles"] == ""


def test_a_new_line_naming_an_oracle_role_is_an_oracle_result_whatever_its_flag(tmp_path: Path) -> None:
    roles = {"task": {"id": "gpt4o", "name": "openai/gpt-4o-2024-08-06", "oracle": False},
             "check": {"id": "oracle", "name": "oracle", "oracle": True},
             "steer": {"id": "gpt4o", "name": "openai/gpt-4o-2024-08-06", "oracle": False}}
    write_run(tmp_path / "m" / "a", task="gridworld", method="csp", model="gpt4o", insts=TWO,
              record={"roles": roles, "method_label": "csp"})  # is_oracle false, as a forged line would say
    text = report(tmp_path / "m")
    assert "No LLM runs among the inputs." in text
    assert "### Model task=gpt4o, check=oracle, steer=gpt4o (oracle" in text


def test_method_variants_get_their_own_columns_and_are_never_pooled(tmp_path: Path) -> None:
    base = {"use_checker": True, "use_complexity": True, "scorer": "ast"}
    write_run(tmp_path / "m" / "csp", task="gridworld", method="csp", model="gpt4o", insts=TWO, method_cfg=base)
    # The same method name with one setting overridden on the command line (method.use_checker=false).
    write_run(tmp_path / "m" / "nocheck", task="gridworld", method="csp", model="gpt4o", insts=ONE_OF_TWO,
              method_cfg={**base, "use_checker": False})
    write_run(tmp_path / "m" / "both", task="gridworld", method="csp", model="gpt4o", insts=ONE_OF_TWO,
              method_cfg={**base, "use_checker": False, "use_complexity": False})
    write_run(tmp_path / "m" / "bound", task="gridworld", method="csp", model="gpt4o", insts=TWO,
              method_cfg={**base, "checker": "validator"})  # +method.checker=validator
    write_run(tmp_path / "m" / "timeout", task="gridworld", method="csp", model="gpt4o", insts=ONE_OF_TWO,
              method_cfg={**base, "timeout_s": 5})
    text = report(tmp_path / "m")
    row = markdown_table(text, "Table I, strict scoring: success % of gpt4o")[0]
    upper = "csp_validator_feedback (upper bound: validator feedback)"
    assert row["csp"] == "100.0 (2/2)"
    assert row["csp_no_checker"] == "50.0 (1/2)"
    assert row["csp[use_checker=false,use_complexity=false]"] == "50.0 (1/2)"
    assert row["csp[timeout_s=5]"] == "50.0 (1/2)"
    assert row[upper] == "100.0 (2/2)"
    assert "Labels marked upper bound fed the task's own validator verdict" in text


def test_published_numbers_sit_only_under_the_papers_exact_method(tmp_path: Path) -> None:
    write_run(tmp_path / "m" / "a", task="gridworld", method="csp", model="gpt4o", insts=TWO)
    write_run(tmp_path / "m" / "b", task="gridworld", method="csp", model="gpt4o", insts=TWO,
              method_cfg={"max_rounds": 5})
    write_run(tmp_path / "m" / "c", task="gridworld", method="csp_no_checker", model="gpt4o", insts=TWO,
              method_cfg={"kind": "csp", "use_checker": False})
    write_report([tmp_path / "m"], tmp_path / "out", draw_plans=False, with_published=True)
    rows = {r["task"]: r for r in markdown_table((tmp_path / "out" / "report.md").read_text(),
                                                  "Table I, strict scoring: success % of gpt4o")}
    published = rows["*gridworld: published GPT-4o*"]
    assert published["csp"] == "*63.6*" and published["csp_no_checker"] == "*58.6*"
    assert published["csp[max_rounds=5]"] == "-"


def test_role_assignments_and_model_strings_are_grouped_apart(tmp_path: Path) -> None:
    write_run(tmp_path / "m" / "a", task="gridworld", method="csp", model="gpt4o", insts=TWO)
    write_run(tmp_path / "m" / "b", task="gridworld", method="csp", model="gpt4o", insts=ONE_OF_TWO,
              model_cfg={"check": "claude"})
    write_run(tmp_path / "m" / "c", task="gridworld", method="csp", model="local", insts=TWO,
              model_cfg={"name": "openai/Qwen2.5-7B"})
    write_run(tmp_path / "m" / "d", task="gridworld", method="csp", model="local", insts=ONE_OF_TWO,
              model_cfg={"name": "openai/Llama-3-8B"})
    text = report(tmp_path / "m")
    models = {r["model"]: r["csp"] for r in markdown_table(llm_part(text), LLM_TABLE)}
    assert models == {"gpt4o": "100.0 (1 tasks)", "task=gpt4o, check=claude, steer=gpt4o": "50.0 (1 tasks)",
                      "local[openai/Qwen2.5-7B]": "100.0 (1 tasks)", "local[openai/Llama-3-8B]": "50.0 (1 tasks)"}


def test_new_lines_are_labelled_by_their_own_fields(tmp_path: Path) -> None:
    """A results line of the new format is reported under its recorded label, not re-derived."""
    write_run(tmp_path / "m" / "a", task="gridworld", method="csp", model="gpt4o", insts=TWO,
              record={"method_label": "csp[use_checker=false]"}, method_cfg={"use_checker": True})
    text = report(tmp_path / "m")
    assert "csp[use_checker=false]" in markdown_table(text, "Table I, strict scoring: success % of gpt4o")[0]
    line = (tmp_path / "m" / "a" / "results.jsonl").read_text().splitlines()[0]
    assert ResultRecord.model_validate_json(line).roles == {}  # the file stays as written


def test_a_run_that_loaded_a_program_says_which_and_is_its_own_column(tmp_path: Path) -> None:
    program = {"path": "outputs/optimize/x/program.json", "sha256": "ab" * 32, "provenance": {
        "task": "gridworld", "method": "csp", "split": "train", "proposer": "none", "optimizer": "mipro",
        "created": "2026-12-01T10:00:00Z",
        "roles": {r: {"id": "gpt4o", "name": "openai/gpt-4o-2024-08-06", "oracle": False}
                  for r in ("task", "check", "steer")}}}
    roles = {r: {"id": "gpt4o", "name": "openai/gpt-4o-2024-08-06", "oracle": False} for r in ("task", "check", "steer")}
    write_run(tmp_path / "m" / "plain", task="gridworld", method="csp", model="gpt4o", insts=ONE_OF_TWO)
    write_run(tmp_path / "m" / "compiled", task="gridworld", method="csp", model="gpt4o", insts=TWO,
              record={"roles": roles, "program": program, "method_label": "csp[program=mipro@abababab]"})
    text = report(tmp_path / "m")
    row = markdown_table(text, "Table I, strict scoring: success % of gpt4o")[0]
    assert (row["csp"], row["csp[program=mipro@abababab]"]) == ("50.0 (1/2)", "100.0 (2/2)")
    runs = text.split("## Runs")[1]
    assert ("program `outputs/optimize/x/program.json` (sha256 abababababab): compiled by mipro on gridworld/train "
            "for csp with gpt4o on 2026-12-01 10:00 UTC") in runs


def test_an_old_run_that_loaded_a_program_is_labelled_from_its_config(tmp_path: Path) -> None:
    write_run(tmp_path / "m" / "a", task="gridworld", method="csp", model="gpt4o", insts=TWO,
              method_cfg={"program": "gone/opt7/program.json"})
    text = report(tmp_path / "m")
    assert "csp[program=unknown@opt7]" in markdown_table(text, "Table I, strict scoring: success % of gpt4o")[0]
    assert "program `gone/opt7/program.json` (provenance not recorded in these results)" in text


def test_results_on_another_split_are_never_pooled_with_the_test_split(tmp_path: Path) -> None:
    write_run(tmp_path / "m" / "test", task="gridworld", method="csp", model="gpt4o", insts=TWO)
    write_run(tmp_path / "m" / "dev", task="gridworld", method="csp", model="gpt4o", insts=ONE_OF_TWO,
              record={"split": "dev"})
    text = report(tmp_path / "m")
    models = {r["model"]: r["csp"] for r in markdown_table(llm_part(text), LLM_TABLE)}
    assert models == {"gpt4o": "100.0 (1 tasks)", "gpt4o · split=dev": "50.0 (1 tasks)"}
