# Any OpenAI-compatible server (vLLM, Ollama, llama.cpp, LM Studio):
#   python -m csp +task=gridworld model=local model.api_base=http://localhost:8000/v1 model.name=openai/Qwen2.5-7B
defaults:
  - schema
  - _self_

id: local
name: openai/local-model
api_base: http://localhost:8000/v1
api_key_env: null   # most local servers need no key; name a variable here if yours does
temperature: 0.0
max_tokens: 4096
cache: false
