# AutoToS (Cao et al. 2024): Thought of Search with automatic feedback over rounds. Unit tests of the model's
# functions each round: generic checks, the goal test, soundness and completeness of successors, all against the
# task's step-wise simulator on states reached from the initial state (a walk by the first step the model's own
# successors offer), never the reference solver. Then csp's search; an illegal plan or a failed search is fed
# back too. Discrete tasks with the step-wise protocol only.
name: autotos
kind: autotos
max_rounds: 5           # writes of the functions, the first included
probe_depth: 4          # steps of the unit tests' walk from the initial state
max_nodes: 200000
search_s: 40
timeout_s: 50
memory_mb: 4096
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
