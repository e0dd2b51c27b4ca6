defaults:
  - schema
  - _self_

id: gpt4o
name: openai/gpt-4o-2024-08-06
api_key_env: OPENAI_API_KEY
temperature: 0.0
max_tokens: 4096
logprobs: false     # set true for SayCan likelihood scoring from log-probabilities
