"""The dspy.LM of LiteLLM's providers: LiteLLM warmed before the first call, each reply's token counts kept,
why it stopped recorded, truncated replies acted on, and failures marked with the role and address they came from.

Provider calls go through DSPy's LiteLLM engine (`engine="litellm"`), chosen deliberately over
DSPy 3.4's native client: LiteLLM reaches every provider and any OpenAI-compatible server by
`api_base`, and its local cost map prices each call without network access, which the budget
cap and the reports rely on. Retries (with DSPy's backoff, honouring `Retry-After`) are DSPy's.
"""

from __future__ import annotations

from typing import Any

import dspy

from csp.faults import CallOrigin, TruncatedReply, attach_origin, note_call
from csp.lm.cache import marks_breakpoints, with_breakpoints
from csp.lm.config import ModelConfig
from csp.lm.model_map import model_max_output_tokens, offline_litellm, wire_name
from csp.lm.usage import USAGE_KEY

# What `warm_litellm` passes on of an LM's settings: enough for LiteLLM to pick the provider's path.
_WARM_KWARGS = ("temperature", "max_tokens", "api_base", "api_key")


def warm_litellm(lm: dspy.LM) -> None:
    """Load now, in this thread, what LiteLLM loads lazily at its first completion for `lm`'s provider.

    Beyond its import, LiteLLM's first completion imports some ninety modules (provider configs, its
    proxy's types, cost-map helpers), builds pydantic models and, for Anthropic, loads a tokenizer.
    Worker threads starting together all queue on those import locks: on 2 cores the first wave of a
    run at concurrency 8 or 16 spent 1.0-1.4 s per instance (quiet; up to 2.9 s at load 6) before its
    first request left, against 0.01-0.03 s for later instances. One offline completion
    (`mock_response`: no request is sent, nothing is charged) loads it all once, here.
    """
    litellm = offline_litellm()
    kwargs = {key: lm.kwargs[key] for key in _WARM_KWARGS if key in lm.kwargs}
    try:
        litellm.completion(model=lm.model, messages=[{"role": "user", "content": "warm-up"}],
                           mock_response="ok", num_retries=0, **kwargs)
        getattr(litellm, "encoding", None)  # the tokenizer its Anthropic path counts tokens with
    except Exception:  # only a warm-up: a real problem is reported by the first real call
        pass


def finish_reason(entry: dict[str, Any]) -> str | None:
    """Why the provider stopped writing one reply (stop, length, tool_calls, content_filter), from its history entry."""
    response = entry.get("response")
    choices = response.get("choices") if isinstance(response, dict) else getattr(response, "choices", None)
    if not choices:
        return None
    first = choices[0]
    reason = first.get("finish_reason") if isinstance(first, dict) else getattr(first, "finish_reason", None)
    return str(reason) if reason else None


def call_origin(config: ModelConfig, role: str | None) -> CallOrigin:
    """Who makes a role's calls, and where they go, as faults name it."""
    sent, provider = wire_name(config.name)
    return CallOrigin(role=role, model_id=config.id, api_base=config.api_base, key_env=config.api_key_env,
                      sent_model=sent, provider=provider, num_retries=config.num_retries, timeout_s=config.timeout_s)


class AccountedLM(dspy.LM):
    """dspy.LM that keeps each reply's token counts where DSPy's cache keeps them, records why each reply
    stopped, acts on truncated replies, and marks its failures with the role and address they came from.

    DSPy clears `usage` on a reply it serves from its cache; the counts stashed in the reply's
    LiteLLM hidden params survive, so cache-served calls can be counted apart, tokens included.
    """

    def __init__(self, model: str, *, config: ModelConfig | None = None, **kwargs: Any):
        super().__init__(model, **kwargs)
        # DSPy's load_state rebuilds an LM from its model string alone; such a copy records and never retries.
        self.config = config or ModelConfig(id=model, name=model)
        self.role: str | None = None  # set on each instance's copy by the evaluator

    def _check_truncation(self, results: Any) -> None:
        # Called once per reply that came from the provider, before DSPy stores it in its cache.
        # DSPy's own check only logs a warning tied to no instance; truncation is acted on in __call__.
        usage = getattr(results, "usage", None)
        hidden = getattr(results, "_hidden_params", None)
        if usage and isinstance(hidden, dict):
            hidden[USAGE_KEY] = {"prompt_tokens": int(getattr(usage, "prompt_tokens", 0) or 0),
                                 "completion_tokens": int(getattr(usage, "completion_tokens", 0) or 0)}

    def update_history(self, entry: dict[str, Any]) -> None:
        entry["finish_reason"] = finish_reason(entry)
        super().update_history(entry)

    def __call__(self, prompt: Any = None, *, messages: Any = None, **kwargs: Any) -> Any:
        origin = self._origin()
        note_call(origin)
        if messages and self.config.prompt_cache and marks_breakpoints(origin.provider):
            messages = with_breakpoints(messages)
        try:
            before = len(self.history)
            outputs = super().__call__(prompt, messages=messages, **kwargs)
            if not self._truncated(before):
                return outputs
            limit = int(kwargs.get("max_tokens") or self.kwargs.get("max_tokens") or 0) or None
            ceiling = model_max_output_tokens(self.config)
            if self.config.on_truncation == "retry" and limit and (ceiling is None or limit < ceiling):
                doubled = min(2 * limit, ceiling) if ceiling else 2 * limit
                before = len(self.history)
                outputs = super().__call__(prompt, messages=messages, **{**kwargs, "max_tokens": doubled})
                if not self._truncated(before):
                    return outputs
                raise TruncatedReply(doubled, retried=True)
            raise TruncatedReply(limit)
        except Exception as exc:
            attach_origin(exc, origin)
            raise

    def _origin(self) -> CallOrigin:
        """Who makes this LM's calls, worked out once per role (it names the provider through LiteLLM)."""
        cached: CallOrigin | None = getattr(self, "_origin_cache", None)
        if cached is None or cached.role != self.role:
            cached = self._origin_cache = call_origin(self.config, self.role)
        return cached

    def _truncated(self, since: int) -> bool:
        """Whether a reply recorded since history entry `since` was cut at the output limit."""
        return any(entry.get("finish_reason") == "length" for entry in self.history[since:])
