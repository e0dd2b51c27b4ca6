"""Run settings for command-line overrides in tests: the run's own composition, under the name tests use."""

from __future__ import annotations

from csp.run.compose import compose_settings as settings_for

__all__ = ["settings_for"]
