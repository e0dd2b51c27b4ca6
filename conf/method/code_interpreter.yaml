# Code Interpreter baseline: dspy.ReAct over InterpretWithPython with one tool, `python`
# (csp.sandbox.python_tool: each call a fresh sandboxed program, no network), then ReAct's final answer.
name: code_interpreter
kind: code_interpreter
max_iters: 6            # tool calls at most, the closing `finish` included
timeout_s: 50           # per tool call
memory_mb: 4096
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
