# Pinned to the model the paper evaluated, for reproducing its numbers.
defaults:
  - schema
  - _self_

id: claude35
name: anthropic/claude-3-5-sonnet-20241022
api_key_env: ANTHROPIC_API_KEY
temperature: 0.0
max_tokens: 4096
