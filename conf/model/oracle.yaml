# The offline oracle: answers every role from the task's reference solver. Not an LLM.
id: oracle
provider: oracle
name: oracle
