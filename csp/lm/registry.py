"""The providers a model config may name, registered by decorator, and what each answers about its models."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, ClassVar

if TYPE_CHECKING:
    import dspy

    from csp.lm.config import ModelConfig
    from csp.lm.usage import CallSettings
    from csp.tasks.base import Instance, Task


class Provider:
    """Who answers a model config's calls: builds its dspy.LM and answers what the harness asks about it.

    A subclass registered with `@register_provider("name")` is the provider `provider: name` in a model
    config selects; the defaults suit a provider that costs nothing, needs no key and has nothing to check.
    """

    name: ClassVar[str] = ""
    # Its answers come from the task's reference solver, not from an LLM: results label the role an oracle
    # role, and oracle roles never reach an LLM table.
    answers_from_reference: ClassVar[bool] = False
    # Its calls cost money (at the config's prices or LiteLLM's model map): they are priced, and a budget cap
    # needs a price for them.
    costs_money: ClassVar[bool] = False

    def build(self, config: ModelConfig, *, task: Task | None, instances: list[Instance], variant: str) -> dspy.LM:
        """The dspy.LM that answers the config's calls (the task and instances are the run's)."""
        raise NotImplementedError(f"provider {self.name!r} builds no LM")

    def describe(self, config: ModelConfig) -> str:
        """The model as outputs name it."""
        return config.name

    def call_settings(self, config: ModelConfig, lm: dspy.LM | None, served: list[str]) -> CallSettings:
        """The settings a role's calls are made with (`served`: the model versions its server reported)."""
        from csp.lm.usage import CallSettings

        return CallSettings(model=config.name, sent_model=config.name, provider=self.name, served_models=served)

    def check_credentials(self, config: ModelConfig) -> None:
        """Raise MissingAPIKey when the config's key is not set; nothing when the provider needs none."""

    def preflight(self, config: ModelConfig, *, key: str, extra_params: dict[str, object] | None,
                  asked_by: str) -> list[str]:
        """Warnings before the first instance; raises ModelRejected for a setting the model does not accept."""
        return []

    def warm(self, lm: dspy.LM) -> str | None:
        """Load now what the LM would load at its first call; names what was loaded (None: nothing to load)."""
        return None


_PROVIDERS: dict[str, Provider] = {}


def register_provider(name: str) -> Callable[[type[Provider]], type[Provider]]:
    """Class decorator: the provider a model config selects with `provider: name`."""

    def register(cls: type[Provider]) -> type[Provider]:
        if name in _PROVIDERS:
            raise ValueError(f"provider {name!r} is already registered")
        cls.name = name
        _PROVIDERS[name] = cls()
        return cls

    return register


def provider_names() -> list[str]:
    """The registered providers, in order of registration."""
    return list(_PROVIDERS)


def get_provider(name: str) -> Provider:
    """The registered provider of that name."""
    try:
        return _PROVIDERS[name]
    except KeyError:
        raise ValueError(f"unknown provider {name!r}; the registered providers are {', '.join(_PROVIDERS)}") from None


def provider_of(config: ModelConfig) -> Provider:
    """The provider that answers a model config's calls."""
    return get_provider(config.provider)
