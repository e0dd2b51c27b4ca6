"""Run settings for command-line overrides, composed as `python -m csp` composes them (for tests)."""

from __future__ import annotations

from typing import Any

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra

from csp.cli.run import CONF_DIR, settings_from
from csp.run.schema import register


def settings_for(*overrides: str) -> Any:
    """RunSettings for these overrides: Hydra compose, then pydantic validation; Hydra is left cleared."""
    register()
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            cfg = compose(config_name="config", overrides=list(overrides))
    finally:
        GlobalHydra.instance().clear()
    return settings_from(cfg)
