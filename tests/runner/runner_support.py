"""Helpers for runner tests: run settings composed exactly as `python -m csp` composes them."""

from __future__ import annotations

from typing import Any

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra

from csp.__main__ import CONF_DIR, settings_from
from csp.schema import register


def settings_for(*overrides: str) -> Any:
    """RunSettings for these command-line overrides (Hydra compose, then pydantic validation)."""
    register()
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            cfg = compose(config_name="config", overrides=list(overrides))
    finally:
        GlobalHydra.instance().clear()
    return settings_from(cfg)


def local_model(base_url: str, name: str = "openai/gpt-4o") -> list[str]:
    """Overrides pointing the `local` model at the loopback server, uncached."""
    return ["model=local", f"model.api_base={base_url}", f"model.name={name}", "model.cache=false",
            "runner.progress=false"]
