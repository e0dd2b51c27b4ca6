# Code Answer with the planning toolkit: one program, told csp_toolkit's API, run once with the toolkit mounted.
# The answer is the program's output if it parses as an answer, else the response text.
name: code_answer_toolkit
kind: code_answer_toolkit
timeout_s: 50           # per program, the paper's limit
memory_mb: 4096
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
