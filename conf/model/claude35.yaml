# Pinned to the model the paper evaluated, for reproducing its numbers.
defaults:
  - schema
  - _self_

id: claude35
name: anthropic/claude-3-5-sonnet-20241022
api_key_env: ANTHROPIC_API_KEY
temperature: 0.0
max_tokens: 4096
# Not in LiteLLM's local cost map, so its published prices are set here (dollars per token):
# $3 / $15 per million input / output tokens; prompt-cache reads $0.30, writes $3.75 per million.
input_cost_per_token: 3.0e-06
output_cost_per_token: 1.5e-05
cache_read_input_token_cost: 3.0e-07
cache_creation_input_token_cost: 3.75e-06
max_output_tokens: 8192   # the model's published output limit, for the preflight
