# Generalized planning (Silver et al., AAAI 2024): from the domain and the first two problems of the task's train
# split, the model writes one program (question on stdin, answer on stdout) for the whole family, debugged on those
# two with four kinds of feedback (exception, timeout, plan syntax, plan semantics from the validator on the
# training problem); the program then runs on every test instance in the sandbox with no model call. Written once
# per run, by the first instance evaluated: the family's cost is paid once and amortised over its instances.
# Discrete and PDDL families with a train split, evaluated open-loop (not boxnet3d's closed loop).
name: genplan
kind: genplan
max_rounds: 5           # writes of the program, the first included
timeout_s: 50           # per program run (training problem or test instance), as for CSP programs
memory_mb: 4096
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
