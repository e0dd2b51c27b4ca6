"""The `python -m csp.tasks` command line, exercised on gridworld: every command and every exit code."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from csp.cli import tasks as cli
from csp.tasks.base import get_task

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def tasks_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A private copy of the gridworld spec and instances, used through CSP_TASKS_DIR."""
    root = tmp_path / "tasks"
    root.mkdir()
    shutil.copy(REPO / "tasks" / "gridworld.yaml", root / "gridworld.yaml")
    shutil.copytree(REPO / "tasks" / "gridworld", root / "gridworld")
    monkeypatch.setenv("CSP_TASKS_DIR", str(root))
    return root


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def one_line_error(err: str) -> bool:
    lines = [line for line in err.splitlines() if line.strip()]
    return len(lines) == 1 and lines[0].startswith("error: ") and "Traceback" not in err


def test_list_counts_instances_per_tier(capsys, tasks_dir: Path) -> None:
    code, out, _ = run(capsys, "list")
    row = next(line for line in out.splitlines() if line.startswith("gridworld"))
    assert code == 0 and " 140 " in row and "t1:20" in row and "t7:20" in row


def test_list_prints_what_each_family_declares_it_offers(capsys) -> None:  # the shipped tasks, PDDL ones too
    code, out, _ = run(capsys, "list")
    rows = {line.split()[0]: line.split() for line in out.splitlines()[1:]}
    # gridworld declares a drawing, a published reader and the paper's facts; boxlift no drawing;
    # a PDDL task is configurable; only boxnet3d runs closed-loop trials.
    assert code == 0 and {"drawing", "published", "paper_reading", "mystery", "replay"} <= set(rows["gridworld"])
    assert "drawing" not in rows["boxlift"] and "bench" in rows["boxlift"]
    assert "configure" in rows["pddl_gripper"] and "configure" not in rows["gridworld"]
    assert [name for name, row in rows.items() if "closed_loop" in row] == ["boxnet3d"]


def test_show_yaml_json_and_prompt(capsys, tasks_dir: Path) -> None:
    code, out, _ = run(capsys, "show", "gridworld", "t2_03")
    data = yaml.safe_load(out)
    assert code == 0 and data["id"] == "t2_03" and data["rows"] == 4 and data["cols"] == 5
    code, out, _ = run(capsys, "show", "gridworld", str(tasks_dir / "gridworld" / "instances" / "t2_03.yaml"),
                       "--json", "--prompt")
    data = json.loads(out)
    assert code == 0 and data["id"] == "t2_03" and "<<<" in data["prompt"] and data["start"] in data["prompt"]
    code, out, _ = run(capsys, "show", "gridworld", "t2_03", "--prompt")
    assert code == 0 and "--- prompt ---" in out and "Wrap the final answer" in out


def test_solve_prints_an_answer_validate_accepts(capsys, tasks_dir: Path, tmp_path: Path) -> None:
    code, out, err = run(capsys, "solve", "gridworld", "t5_07")
    stored = yaml.safe_load((tasks_dir / "gridworld" / "instances" / "t5_07.yaml").read_text())["reference"]
    assert code == 0 and out.strip() == stored["answer"] and f"cost {stored['cost']:g}" in err
    answer = tmp_path / "answer.txt"
    answer.write_text(out)
    code, out, _ = run(capsys, "validate", "gridworld", "t5_07", str(answer))
    assert code == 0 and json.loads(out)["valid"] is True
    code, out, err = run(capsys, "solve", "gridworld", "t5_07", "--fresh", "--budget", "1")
    assert code == 0 and "fresh" in err and json.loads(out)[0] == json.loads(stored["answer"])[0]


def test_validate_invalid_answer_exits_1_with_one_json_line(capsys, tasks_dir: Path, tmp_path: Path) -> None:
    answer = tmp_path / "answer.txt"
    answer.write_text("I think the robot should just wander.")
    for scoring in ("strict", "paper"):
        code, out, _ = run(capsys, "validate", "gridworld", "t1_00", str(answer), "--scoring", scoring)
        assert code == 1 and len(out.strip().splitlines()) == 1
        verdict = json.loads(out)
        # The released Gridworld checker reads a response without `<<<...>>>` as the empty list.
        assert verdict["valid"] is False and verdict["code"] == {"strict": "malformed", "paper": "empty_plan"}[scoring]


@pytest.mark.parametrize("kind", ["missing answer", "unknown task", "unknown id", "missing yaml", "unreadable yaml",
                                  "other task's yaml", "directory answer"])
def test_validate_bad_input_exits_2_with_one_line(capsys, tasks_dir: Path, tmp_path: Path, kind: str) -> None:
    answer = tmp_path / "answer.txt"
    answer.write_text('["C1,1"]')
    garbage = tmp_path / "garbage.yaml"
    garbage.write_text("rows: [unclosed\n  - : :")
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text(yaml.safe_dump({"task": "blocks", "id": "x", "tier": 1, "seed": 1, "initial": [["A"]]}))
    task, instance, answer_path = {
        "missing answer": ("gridworld", "t1_00", str(tmp_path / "nope.txt")),
        "unknown task": ("no_such_task", "t1_00", str(answer)),
        "unknown id": ("gridworld", "t9_99", str(answer)),
        "missing yaml": ("gridworld", str(tmp_path / "absent.yaml"), str(answer)),
        "unreadable yaml": ("gridworld", str(garbage), str(answer)),
        "other task's yaml": ("gridworld", str(wrong), str(answer)),
        "directory answer": ("gridworld", "t1_00", str(tmp_path)),
    }[kind]
    code, out, err = run(capsys, "validate", task, instance, answer_path)
    assert code == 2 and out == "" and one_line_error(err), err


def test_malformed_spec_yaml_exits_2(capsys, tasks_dir: Path) -> None:
    (tasks_dir / "gridworld.yaml").write_text("task: gridworld\ntiers: [unclosed\n")
    code, _, err = run(capsys, "generate", "gridworld", "--check")
    assert code == 2 and one_line_error(err) and "malformed task spec" in err
    (tasks_dir / "gridworld.yaml").write_text("task: gridworld\nper_tier: -3\nseed: 1\ntiers: []\n")
    code, _, err = run(capsys, "generate", "gridworld")
    assert code == 2 and one_line_error(err)


def test_generate_check_detects_changes_and_generate_restores(capsys, tasks_dir: Path) -> None:
    inst_dir = tasks_dir / "gridworld" / "instances"
    code, out, _ = run(capsys, "generate", "gridworld", "--check")
    assert code == 0 and "all 140" in out
    original = {p.name: p.read_text() for p in inst_dir.glob("*.yaml")}
    edited = yaml.safe_load(original["t3_04.yaml"])
    edited["start"] = edited["goals"][0]
    (inst_dir / "t3_04.yaml").write_text(yaml.safe_dump(edited, sort_keys=False))
    (inst_dir / "t3_19.yaml").unlink()
    shutil.copy(inst_dir / "t1_00.yaml", inst_dir / "t8_00.yaml")
    code, out, _ = run(capsys, "generate", "gridworld", "--check")
    assert code == 1 and "changed: t3_04" in out and "new: t3_19" in out and "stale: t8_00" in out
    assert "t1_00" not in out
    code, out, _ = run(capsys, "generate", "gridworld")
    assert code == 0 and "2 solved now" in out and "1 stale" in out
    # Unchanged instances keep their stored references byte for byte; re-solved ones differ only in timing.
    now = {p.name: p.read_text() for p in inst_dir.glob("*.yaml")}
    assert set(now) == set(original)
    for name, text in original.items():
        if name in {"t3_04.yaml", "t3_19.yaml"}:
            a, b = yaml.safe_load(text), yaml.safe_load(now[name])
            a["reference"].pop("seconds"), b["reference"].pop("seconds")
            assert a == b
        else:
            assert now[name] == text, name
    assert run(capsys, "generate", "gridworld", "--check")[0] == 0


def test_generate_reports_an_instance_it_cannot_give_a_reference(capsys, tasks_dir: Path,
                                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    inst_dir = tasks_dir / "gridworld" / "instances"
    (inst_dir / "t2_05.yaml").unlink()  # the one instance generate must solve again

    def broken(instance, budget_s=None):
        raise RuntimeError("solver out of order")

    monkeypatch.setattr(get_task("gridworld"), "solve", broken)
    code, out, _ = run(capsys, "generate", "gridworld")
    assert code == 1 and "wrote 139 instances" in out and "0 solved now" in out
    assert "not written: t2_05: no reference (RuntimeError: solver out of order)" in out
    assert not (inst_dir / "t2_05.yaml").exists()


def test_verify_prints_the_table_and_passes(capsys, tasks_dir: Path) -> None:
    code, out, _ = run(capsys, "verify", "gridworld")
    row = next(line for line in out.splitlines() if line.startswith("gridworld")).split()
    assert code == 0 and "stored plans valid" in out
    assert row[1:5] == ["140", "140", "140", "140"]


@pytest.mark.parametrize("corruption", ["cost", "plan"])
def test_verify_fails_on_a_bad_stored_reference(capsys, tasks_dir: Path, corruption: str) -> None:
    path = tasks_dir / "gridworld" / "instances" / "t4_02.yaml"
    data = yaml.safe_load(path.read_text())
    ref = data["reference"]
    if corruption == "cost":
        ref["cost"] += 1
        ref["lower_bound"] += 1
    else:
        ref["answer"] = json.dumps(json.loads(ref["answer"])[:-1])
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    code, out, _ = run(capsys, "verify", "gridworld", "--budget", "1")
    row = next(line for line in out.splitlines() if line.startswith("gridworld ")).split()
    assert code == 1 and row[2] == "139" and "t4_02" in out


def test_verify_catches_a_false_optimality_claim_by_re_solving(capsys, tasks_dir: Path) -> None:
    # A valid but one-move-longer plan stored as proven optimal: only re-solving can expose it.
    path = tasks_dir / "gridworld" / "instances" / "t4_02.yaml"
    data = yaml.safe_load(path.read_text())
    ref = data["reference"]
    cells = json.loads(ref["answer"])
    ref["answer"] = json.dumps(cells + [cells[-2]])
    ref["cost"] = ref["lower_bound"] = ref["cost"] + 1
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    code, out, _ = run(capsys, "verify", "gridworld")
    row = next(line for line in out.splitlines() if line.startswith("gridworld ")).split()
    assert code == 1 and row[2] == "140" and "t4_02: re-solved cost" in out


def test_verify_of_unknown_task_is_bad_input(capsys, tasks_dir: Path) -> None:
    code, _, err = run(capsys, "verify", "nope")
    assert code == 2 and one_line_error(err)


def test_verify_task_without_instances_fails(capsys, tasks_dir: Path) -> None:
    shutil.rmtree(tasks_dir / "gridworld" / "instances")
    code, out, _ = run(capsys, "verify", "gridworld")
    assert code == 1 and "no instances" in out


def test_render_png_and_gif(capsys, tasks_dir: Path, tmp_path: Path) -> None:
    answer = tmp_path / "answer.txt"
    answer.write_text(yaml.safe_load((tasks_dir / "gridworld" / "instances" / "t1_00.yaml").read_text())
                      ["reference"]["answer"])
    code, out, _ = run(capsys, "render", "gridworld", "t1_00", "-o", str(tmp_path / "a.png"))
    assert code == 0 and (tmp_path / "a.png").read_bytes()[:4] == b"\x89PNG"
    code, out, _ = run(capsys, "render", "gridworld", "t1_00", str(answer), "-o", str(tmp_path / "b.gif"), "--gif",
                       "--frames", "3")
    assert code == 0 and (tmp_path / "b.gif").read_bytes()[:3] == b"GIF"


def test_render_without_a_renderer_is_one_line(capsys, tasks_dir: Path, tmp_path: Path, monkeypatch) -> None:
    import csp.report.render

    def no_drawer(name: str):
        raise ValueError(f"task {name!r} has no renderer")

    monkeypatch.setattr(csp.report.render, "drawer", no_drawer)
    code, _, err = run(capsys, "render", "gridworld", "t1_00", "-o", str(tmp_path / "a.png"))
    assert code == 2 and one_line_error(err) and "no renderer" in err
    assert not (tmp_path / "a.png").exists()


@pytest.mark.parametrize("argv", [["frobnicate"], ["validate", "gridworld"], [],
                                  ["validate", "gridworld", "t1_00", "x", "--scoring", "lenient"]])
def test_usage_errors_exit_2_with_one_line(capsys, argv: list[str]) -> None:
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and one_line_error(err), err


def test_command_table_is_extensible(capsys) -> None:
    @cli.command("hello", "say hello", cli.arg("who"))
    def hello(args) -> int:
        print(f"hello {args.who}")
        return 0

    try:
        assert run(capsys, "hello", "there")[:2] == (0, "hello there\n")
    finally:
        del cli.COMMANDS["hello"]


def test_module_entry_point_in_a_subprocess(tasks_dir: Path, tmp_path: Path) -> None:
    answer = tmp_path / "answer.txt"
    answer.write_text('<<<["C1,1", "C9,9"]>>>')
    env = {**os.environ, "CSP_TASKS_DIR": str(tasks_dir)}
    argv = [sys.executable, "-m", "csp.tasks", "validate", "gridworld", "t1_00", str(answer)]
    done = subprocess.run(argv, capture_output=True, text=True, env=env, cwd=REPO, timeout=120)
    assert done.returncode == 1 and json.loads(done.stdout)["code"] == "off_grid" and "Traceback" not in done.stderr
