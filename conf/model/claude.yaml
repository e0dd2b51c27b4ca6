# A current Claude Sonnet through LiteLLM.
defaults:
  - schema
  - _self_

id: claude
name: anthropic/claude-sonnet-5-5
api_key_env: ANTHROPIC_API_KEY
temperature: 1.0   # the only temperature this model accepts (LiteLLM's model metadata)
max_tokens: 4096
