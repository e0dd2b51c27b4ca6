# The offline oracle: answers every role from the task's reference solver. Not an LLM.
defaults:
  - schema
  - _self_

id: oracle
provider: oracle
name: oracle
