defaults:
  - schema
  - _self_

id: mistral_large
name: mistral/mistral-large-latest
api_key_env: MISTRAL_API_KEY
temperature: 0.0
max_tokens: 4096
