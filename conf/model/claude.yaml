# A current Claude Sonnet through LiteLLM.
defaults:
  - schema
  - _self_

id: claude
name: anthropic/claude-sonnet-5-5
api_key_env: ANTHROPIC_API_KEY
temperature: 0.0
max_tokens: 4096
