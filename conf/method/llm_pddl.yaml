# LLM+P (Liu et al. 2023): the model writes the PDDL problem of the question, given the task's PDDL domain and one
# worked example (the first problem of the task's train split, question and PDDL problem); Fast Downward solves it
# inside the sandbox (up_fast_downward's build, read-only); the plan is mapped back to the task's answer by the
# task's PDDL encoding. PDDL families, and native families shipping a faithful encoding (blocksworld, gridworld).
name: llm_pddl
kind: llm_pddl
search: astar(lmcut())  # Fast Downward's search on the model's problem (optimal; LLM+P's optimal setting)
planner_s: 40           # the planner's own overall time limit
timeout_s: 50           # the sandbox's wall clock, as for CSP programs
memory_mb: 4096
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
