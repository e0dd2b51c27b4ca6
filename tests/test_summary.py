"""The run summary names the vocabulary variant and the benchmark version its numbers come from."""

from csp.run.results import ResultRecord
from csp.run.summary import summary_markdown
from csp.tasks.base import Verdict


def record(variant: str, version: int | None) -> ResultRecord:
    verdict = Verdict.ok()
    return ResultRecord(instance_id="t1_00", task="gridworld", tier=1, split="test", variant=variant,
                        method="csp", model="oracle", is_oracle=True, strict=verdict, paper=verdict,
                        success_strict=True, success_paper=True, benchmark_version=version,
                        instances_hash="abc123" if version else None)


def test_a_mystery_run_says_so_and_names_its_benchmark_version():
    text = summary_markdown([record("mystery", 3)], title="t", oracle=True)
    assert "Variant: `mystery`." in text
    assert "Benchmark: version 3 (instances abc123)." in text


def test_a_plain_run_of_an_unversioned_benchmark_adds_neither_line():
    text = summary_markdown([record("plain", None)], title="t", oracle=True)
    assert "Variant:" not in text and "Benchmark:" not in text
