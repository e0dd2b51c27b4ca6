"""Helpers for runner tests: run settings composed exactly as `python -m csp` composes them."""

from __future__ import annotations

from csp.testing.settings import settings_for

__all__ = ["local_model", "settings_for"]


def local_model(base_url: str, name: str = "openai/gpt-4o") -> list[str]:
    """Overrides pointing the `local` model at the loopback server, uncached."""
    return ["model=local", f"model.api_base={base_url}", f"model.name={name}", "model.cache=false",
            "runner.progress=false"]
