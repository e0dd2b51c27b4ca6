"""The shipped model providers, registered on import: `litellm` (any model LiteLLM reaches) and `oracle`."""

from csp.lm.providers import litellm, oracle

__all__ = ["litellm", "oracle"]
