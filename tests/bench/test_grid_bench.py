"""`python -m csp.bench grid`: an experiment's cells with the oracle, a sample per tier, its extrapolation."""

from __future__ import annotations

import pytest

from csp.bench import grid
from csp.tasks.store import load_instances


def test_the_paper_grid_is_its_seven_tasks_by_six_methods_with_the_oracle_as_the_model():
    cells = grid.experiment_cells("paper_table1")
    assert len(cells) == 42 and len({c.name for c in cells}) == 42
    assert all(c.overrides[-1] == "model=oracle" and not any(o.startswith("model=gpt") for o in c.overrides)
               for c in cells)
    assert grid.Cell(name="path_drones hmas2", overrides=["+task=path_drones", "method=hmas2", "model=oracle"]) in cells


def test_an_unknown_experiment_names_the_shipped_ones():
    with pytest.raises(ValueError, match="paper_table1"):
        grid.experiment_cells("no_such_grid")


def test_the_sample_takes_the_first_instances_of_every_tier():
    instances = load_instances("boxlift")
    ids = grid.sample_ids(instances, 2)
    tiers = [next(i.tier for i in instances if i.id == x) for x in ids]
    assert len(ids) == 28 and sorted(set(tiers)) == list(range(1, 15)) and all(tiers.count(t) == 2 for t in set(tiers))


def test_the_estimate_weights_each_tiers_mean_by_its_instances_and_divides_by_the_samples_parallelism():
    instances = load_instances("boxlift")  # 14 tiers of 10
    seconds = {f"t{t}_00": float(t) for t in range(1, 15)}
    sample = grid.CellRun(instances=14, setup_s=3.0, wall_s=sum(seconds.values()) / 2, seconds=seconds,
                          tiers={f"t{t}_00": t for t in range(1, 15)}, solved=14)
    est = grid.estimate(grid.Cell(name="boxlift x", overrides=[]), sample, instances)
    serial = 10 * sum(range(1, 15))
    # Each instance's share of the wall: its own seconds over the two the sample kept busy at once.
    assert est.mean_s == pytest.approx(serial / 2 / 140) and est.top_tier == 14 and est.top_tier_s == 7.0
    assert est.wall_s == pytest.approx(3.0 + serial / 2)  # the sample kept two instances busy at once
    partial = sample.model_copy(update={"seconds": {"t1_00": 1.0}, "tiers": {"t1_00": 1}})
    with pytest.raises(ValueError, match="tier"):
        grid.estimate(grid.Cell(name="boxlift x", overrides=[]), partial, instances)


def test_the_command_samples_a_cell_and_prints_its_row_and_the_estimate(tmp_path, capsys):
    assert grid.main(["--cells", "boxnet only_question", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    rows = [line for line in out.splitlines() if line.startswith("| boxnet only_question |")]
    assert len(rows) == 1 and "| 7 |" in rows[0] and "solved 7/7" in rows[0]
    assert "full-grid estimate:" in out and "(140 instances)" in out
    assert (tmp_path / "sample" / "00" / "results.jsonl").read_text().count("\n") == 7


@pytest.mark.parametrize("argv", [["--per-tier", "0"], ["--experiment", "no_such_grid"], ["--cells", "no_such_cell"]])
def test_bad_arguments_exit_2_with_one_line(argv, capsys):
    assert grid.main(argv) == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_a_cell_that_leaves_stdout_on_dev_null_does_not_silence_the_rows_after_it(capfd):
    import os

    with grid.stdout_kept():  # as two threads' interleaved pybullet silencers can leave it
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.close(null)
    os.write(1, b"| the next row |\n")
    assert capfd.readouterr().out == "| the next row |\n"


def test_a_cells_outcome_says_why_the_oracle_left_an_instance_unsolved():
    run = grid.CellRun(instances=2, setup_s=0.0, wall_s=1.0, seconds={"t7_00": 1.0, "t7_10": 1.0},
                       tiers={"t7_00": 7, "t7_10": 7}, solved=1, unsolved={"goal_missed": 1},
                       why={"t7_10": "not proven: no coordinated plan within 120 routes"})
    assert grid._outcome(run) == "solved 1/2 (1 goal_missed; t7_10 not proven: no coordinated plan within 120 routes)"
