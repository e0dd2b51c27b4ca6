"""Published reference rows (only when asked, always marked) and the figures written as real PNGs."""

from __future__ import annotations

import csv
from pathlib import Path

from PIL import Image
from report_fixtures import markdown_table

from csp.report import published as pub
from csp.report.build import write_report

GPT4O_STRICT = "Table I, strict scoring: success % of gpt4o"


def test_published_rows_absent_without_the_flag(runs_dir: Path, tmp_path: Path) -> None:
    write_report([runs_dir], tmp_path / "out", draw_plans=False)
    text = (tmp_path / "out" / "report.md").read_text()
    # (the test's own folder name contains the word, so look for the markers themselves)
    assert "published GPT-4o" not in text and ": published" not in text and "Published reference" not in text
    html = (tmp_path / "out" / "report.html").read_text()
    assert '<tr class="published">' not in html and 'class="badge published-badge"' not in html
    assert not (tmp_path / "out" / "published.csv").exists()


def test_published_rows_marked_and_kept_out_of_the_oracle_section(runs_dir: Path, tmp_path: Path) -> None:
    write_report([runs_dir], tmp_path / "out", with_published=True, draw_plans=False)
    text = (tmp_path / "out" / "report.md").read_text()
    rows = {r["task"]: r for r in markdown_table(text, GPT4O_STRICT)}
    published = rows["*gridworld: published GPT-4o*"]
    assert (published["csp"], published["code_answer"]) == ("*63.6*", "*46.7*")
    assert rows["*blocksworld: published GPT-4o*"]["csp"] == "*48.2*"
    assert rows["*average: published GPT-4o (7 tasks)*"]["code_answer"] == "*30.5*"
    assert rows["gridworld"]["csp"] == "50.0 (2/4)"  # our own row is unchanged beside it
    oracle_part = text.split("## Oracle runs")[1].split("## Published reference")[0]
    assert "published GPT-4o" not in oracle_part and ": published" not in oracle_part
    models = {r["model"]: r for r in markdown_table(text, "Average success % per model, strict scoring")}
    assert models["*claude35 (Claude-3.5-Sonnet): published, 7 tasks*"]["csp"] == "*63.9*"
    html = (tmp_path / "out" / "report.html").read_text()
    assert html.count('<tr class="published">') >= 3 and "published-badge" in html
    values = list(csv.DictReader(open(tmp_path / "out" / "published.csv")))
    assert len(values) == 7 * 8 + 8 + 3 + 3
    assert {"model": "mistral_large", "task": "average", "method": "code_answer", "success_pct": "26.9"}.items() \
        <= next(v for v in values if v["model"] == "mistral_large" and v["method"] == "code_answer").items()


def test_published_data_keyed_by_our_names() -> None:
    assert pub.table_i("shape_formation", "csp_no_complexity") == 7.1
    assert pub.table_i("boxnet_v2", "csp") is None
    assert pub.average("gpt4o", "csp") == 52.3 and pub.average("mistral_large", "saycan") is None
    # The published averages are the means of the published Table I rows (to the paper's rounding).
    for i, method in enumerate(pub.METHODS):
        mean = sum(pub.table_i(t, method) or 0.0 for t in pub.paper_tasks()) / len(pub.paper_tasks())
        assert abs(mean - pub.average("gpt4o", method)) < 0.15, (method, i)


def assert_png(path: Path) -> None:
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert path.stat().st_size > 8_000
    with Image.open(path) as image:
        image.verify()
    with Image.open(path) as image:
        assert min(image.size) > 200
        histogram = image.convert("L").histogram()
        assert sum(1 for count in histogram if count) > 10  # drawn content, not a blank canvas


def test_figures_are_written_as_real_pngs(runs_dir: Path, tmp_path: Path) -> None:
    written = write_report([runs_dir], tmp_path / "out", draw_plans=False)
    plots = tmp_path / "out" / "plots"
    for name in ("success_by_tier_gpt4o.png", "ratio_gpt4o.png", "success_by_tier_oracle.png"):
        assert plots / name in written
        assert_png(plots / name)
    # No run of the fixture differs in max_rounds, so there is no rounds figure to draw.
    assert not list(plots.glob("success_by_rounds_*"))
    assert "data:image/png;base64," in (tmp_path / "out" / "report.html").read_text()
