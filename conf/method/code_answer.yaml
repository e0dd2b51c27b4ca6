# Code Answer baseline: think step by step, one WriteProgram call, the program run once in the sandbox.
# The answer is the program's output if it parses as an answer, else the response text.
name: code_answer
kind: code_answer
timeout_s: 50           # per program, the paper's limit
memory_mb: 4096
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
