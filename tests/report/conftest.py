"""Fixtures of the report tests (the run folders themselves are built in report_fixtures)."""

from report_fixtures import runs_dir

__all__ = ["runs_dir"]
