"""Hydra structured-config schemas, derived from the pydantic models so fields are declared once."""

from __future__ import annotations

import dataclasses
from typing import Any

from hydra.core.config_store import ConfigStore
from pydantic import BaseModel

from csp.lm import ModelConfig


def dataclass_of(model: type[BaseModel], name: str) -> type:
    """A dataclass with the pydantic model's fields and defaults (pydantic still validates types)."""
    fields = []
    for field_name, info in model.model_fields.items():
        default = None if info.is_required() else info.get_default(call_default_factory=True)
        fields.append((field_name, Any, dataclasses.field(default=default)))
    return dataclasses.make_dataclass(name, fields)


def register() -> None:
    """Store the schemas every `conf/model/*.yaml` extends through its defaults list."""
    ConfigStore.instance().store(group="model", name="schema", node=dataclass_of(ModelConfig, "ModelSchema"))
