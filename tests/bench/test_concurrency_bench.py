"""`python -m csp.bench concurrency` in its quick mode: a row per protocol and concurrency, every instance solved.

No timing is asserted: these check that the rows are produced and their figures are sane and consistent.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from csp.bench import concurrency
from csp.cli.bench import topics


def test_the_benchmark_is_a_topic_of_the_bench_command() -> None:
    assert "concurrency" in topics()


def test_quick_mode_prints_a_row_per_protocol_and_concurrency(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", "dummy")
    monkeypatch.setenv("ANTHROPIC_API_KEY", "dummy")
    out = tmp_path / "rows.json"
    code = concurrency.main(["--instances", "2", "--concurrency", "1", "2", "--delay-ms", "20", "--same-process",
                             "--json", str(out)])
    printed = capsys.readouterr().out
    assert code == 0
    assert "ideal = total server time / concurrency + total sandbox time / min(concurrency" in printed
    rows = json.loads(out.read_text())
    assert [(r["protocol"], r["concurrency"]) for r in rows] == [("openai", 1), ("openai", 2),
                                                                 ("anthropic", 1), ("anthropic", 2)]
    table = [line for line in printed.splitlines() if " | " in line]
    assert len(table) == 1 + len(rows)  # the header and one line per row
    for row in rows:
        assert row["instances"] == row["solved"] == 2 and row["failed"] == []
        assert row["wall_s"] > 0 and row["ideal_s"] > 0 and row["bound_s"] > 0
        assert math.isclose(row["ratio"], row["wall_s"] / row["ideal_s"])
        assert row["bound_s"] <= row["ideal_s"] + 1e-9
        assert row["requests"] >= row["instances"] and row["server_s"] >= row["requests"] * 0.02
        assert 1 <= row["max_in_flight"] <= row["concurrency"]
        # each instance's first request was seen and came after the instance began
        assert len(row["startup_first"]) + len(row["startup_later"]) == row["instances"]
        assert len(row["startup_first"]) == row["concurrency"]
        assert all(s >= 0 for s in row["startup_first"] + row["startup_later"])


def test_figures_split_the_first_wave_from_the_later_instances() -> None:
    began = {"a": 10.0, "b": 10.1, "c": 11.0, "d": 11.5}
    run = {"wall_s": 4.0, "setup_s": 1.0, "began": began,
           "records": [{"id": i, "ok": i != "d", "error": None, "calls": 2,
                        "timing": {"lm_s": 1.0, "sandbox_s": 0.5}} for i in began]}
    # two requests per instance, 0.4 s each; the first wave's first request leaves 0.5 s after it began
    served = [(i, began[i] + (0.5 if i in "ab" else 0.1) + k, began[i] + (0.9 if i in "ab" else 0.5) + k)
              for i in began for k in (0, 1)]
    row = concurrency.figures("openai", 2, run, {"served": served, "max_in_flight": 2}, cores=2, load=(0.1, 0.2))
    assert row.solved == 3 and row.failed == ["d"]
    assert math.isclose(row.server_s, 8 * 0.4)
    assert math.isclose(row.ideal_s, 8 * 0.4 / 2 + 4 * 0.5 / 2)
    assert math.isclose(row.bound_s, max((3.2 + 2.0) / 2, 2.0 / 2))
    assert row.startup_first == pytest.approx([0.5, 0.5]) and row.startup_later == pytest.approx([0.1, 0.1])
    assert row.overhead_first == pytest.approx([0.2, 0.2]) and row.overhead_later == pytest.approx([0.2, 0.2])
    assert concurrency.row_cells(row)[:3] == ["openai", "2", "3/4"]
