"""The `oracle` model: answers every role from the harness-side reference solver and validator, never an LLM."""
