"""Run settings from the `conf/` tree: Hydra composes the config, pydantic validates it into RunSettings."""

from __future__ import annotations

import functools
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

from csp.conf import CONF_DIR
from csp.errors import UsageError

if TYPE_CHECKING:  # the settings model loads DSPy; command lines import this module before they need it
    from csp.run.settings import RunSettings

__all__ = ["compose_settings", "conf_composer", "group_options", "load_model_config", "method_entry", "settings_from"]
# Hydra's compose API keeps its state in one process-wide object; one composition at a time.
_COMPOSING = threading.Lock()


def group_options(group: str) -> list[str]:
    """The config names of one `conf/` group (task, model, method, ...)."""
    return sorted(p.stem for p in (CONF_DIR / group).glob("*.yaml"))


def load_model_config(model_id: str) -> dict[str, Any]:
    """The fields of `conf/model/<model_id>.yaml`, without Hydra's defaults list."""
    import yaml

    path = CONF_DIR / "model" / f"{model_id}.yaml"
    if not path.exists():
        raise UsageError(f"unknown model {model_id!r}; choose one of: {', '.join(group_options('model'))}")
    data = yaml.safe_load(path.read_text())
    data.pop("defaults", None)  # Hydra's schema reference, not a model field
    return data


def settings_from(cfg: Any) -> RunSettings:
    """Validate the composed Hydra config with pydantic (OmegaConf does not take pydantic models)."""
    from omegaconf import OmegaConf
    from pydantic import ValidationError

    from csp.run.settings import RunSettings

    data = OmegaConf.to_container(cfg, resolve=True)
    if not isinstance(data, dict):
        raise UsageError("invalid config: the composed config is not a mapping")
    data.pop("hydra", None)
    data.pop("experiment", None)
    model = data.get("model") or {}
    roles = {}
    for role in ("task", "check", "steer"):
        if model.get(role):
            roles[role] = load_model_config(str(model[role]))
    data["roles"] = roles
    try:
        return RunSettings.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        raise UsageError(f"invalid config: {'.'.join(map(str, first['loc']))}: {first['msg']}") from None


def compose_settings(*overrides: str, config_name: str = "config") -> RunSettings:
    """RunSettings for command-line overrides, composed as `python -m csp` composes them; Hydra is left cleared."""
    from hydra import compose

    from csp.run.schema import register

    register()
    with conf_composer():
        cfg = compose(config_name=config_name, overrides=list(overrides))
    return settings_from(cfg)


@contextmanager
def conf_composer() -> Iterator[None]:
    """Hydra's compose API over `conf/`, leaving a running Hydra job (a sweep calling this) as it was."""
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    with _COMPOSING:
        outer = GlobalHydra.instance().hydra if GlobalHydra.instance().is_initialized() else None
        GlobalHydra.instance().clear()
        try:
            with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
                yield
        finally:
            GlobalHydra.instance().clear()
            if outer is not None:
                GlobalHydra.instance().initialize(outer)


@functools.cache
def _method_entries() -> dict[str, dict[str, Any]]:
    """Every `conf/method/<name>.yaml` as Hydra composes it (its defaults list applied), read once per process."""
    from hydra import compose
    from omegaconf import OmegaConf

    entries: dict[str, dict[str, Any]] = {}
    with conf_composer():
        for name in group_options("method"):
            composed = OmegaConf.to_container(compose(config_name=f"method/{name}").method, resolve=True)
            assert isinstance(composed, dict)  # a conf/method file is a mapping
            entries[name] = {str(k): v for k, v in composed.items()}
    return entries


def method_entry(name: str) -> dict[str, Any]:
    """A conf/method entry with its defaults list applied, a copy the caller may change ({} when there is none)."""
    import copy

    return copy.deepcopy(_method_entries().get(name, {}))
