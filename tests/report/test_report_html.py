"""report.html in headless Chromium: offline, links to instance pages that show the instance's verdict."""

from __future__ import annotations

from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import urljoin

from report_chromium import dump_dom
from report_fixtures import TRANSCRIPT, Inst, write_run

from csp.report.build import write_report
from csp.tasks.store import find_instance


class Dom(HTMLParser):
    """Links, resource URLs, the text of every element with a class, and all text, of one page."""

    def __init__(self, text: str):
        super().__init__()
        self.links: dict[str, str] = {}  # data-instance (or link text) -> href
        self.urls: list[str] = []
        self.tags: list[str] = []
        self.by_class: dict[str, list[str]] = {}
        self._open: list[tuple[str, str | None]] = []
        self.text: list[str] = []
        self.feed(text)

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        self.tags.append(tag)
        self.urls += [v for k, v in attrs if k in {"src", "href"} and v]
        href = a.get("href")
        if tag == "a" and href:
            self.links[a.get("data-instance") or f"text:{href}"] = href
        if tag not in {"br", "img", "meta", "link", "input"}:
            self._open.append((tag, a.get("class")))

    def handle_endtag(self, tag: str) -> None:
        while self._open:
            if self._open.pop()[0] == tag:
                break

    def handle_data(self, data: str) -> None:
        self.text.append(data)
        for _tag, css in self._open:
            for name in (css or "").split():
                self.by_class.setdefault(name, []).append(data)

    def of(self, css: str) -> str:
        return "".join(self.by_class.get(css, []))

    @property
    def all_text(self) -> str:
        return "".join(self.text)


def offline(dom: Dom) -> None:
    external = [u for u in dom.urls if "://" in u and not u.startswith("file://")]
    assert not external, external
    assert "script" not in dom.tags and "link" not in dom.tags


def test_index_links_to_an_instance_page_that_shows_its_verdict(runs_dir: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    write_report([runs_dir], out, draw_plans=False)
    index_url = (out / "report.html").as_uri()
    index = Dom(dump_dom(index_url))
    offline(index)
    assert "Table I, strict scoring: success % of gpt4o" in index.all_text
    assert any(u.startswith("data:image/png;base64,") for u in index.urls)
    page_url = urljoin(index_url, index.links["A/t1_01"])
    page = Dom(dump_dom(page_url))
    offline(page)
    # The fixture's t1_01 of run A failed strict scoring with goal_not_reached and passed paper scoring.
    assert "invalid: goal_not_reached" in page.of("verdict-strict")
    assert "the last state is not the goal" in page.of("verdict-strict")
    assert page.of("verdict-paper").startswith("valid")
    assert "t1_01" in page.all_text and "gridworld" in page.all_text
    # The prompt's markup is shown as text, never run.
    assert "<script>alert(1)</script>" in page.of("prompt") and "script" not in page.tags
    for shown in ("PLANNED-OUTPUT-1", "CHECKER-SAYS-WRONG", "STEER-GUIDANCE-1", "searches with a queue", "Round 2"):
        assert shown in page.all_text, shown
    assert page.of("decision") == "continue"
    back_href = next(h for h in page.links.values() if h.endswith("report.html"))
    assert urljoin(page_url, back_href) == index_url
    # An instance without a transcript still has a page with its verdict.
    other = Dom(dump_dom(urljoin(index_url, index.links["D/t1_00"])))
    assert other.of("verdict-strict").startswith("valid") and "oracle: reference solver, not an LLM" in other.all_text


def test_motion_task_page_shows_the_rendered_plan(tmp_path: Path) -> None:
    instance = find_instance("shape_formation", "t1_00")
    assert instance.reference is not None
    transcript = {**TRANSCRIPT, "instance_id": "t1_00", "answer": instance.reference.answer}
    write_run(tmp_path / "runs" / "S", task="shape_formation", method="csp", model="gpt4o",
              insts=[Inst("t1_00", 1, True, True, 1.0)], transcripts={"t1_00": transcript})
    out = tmp_path / "out"
    write_report([tmp_path / "runs"], out)
    html = (out / "report.html").read_text()
    href = html.split('data-instance="S/t1_00" href="')[1].split('"')[0]
    page = (out / href).read_text()
    assert '<img class="plot" alt="rendered plan" src="t1_00.png">' in page
    png = (out / href).with_suffix(".png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5_000
