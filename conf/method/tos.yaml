# Thought of Search (Katz et al., NeurIPS 2024): the model writes initial_state(), successors(state) and
# is_goal(state) (optionally heuristic(state)) over a state representation of its own, from the question and
# the step-wise protocol's action syntax (the texts of the actions legal in the initial state). csp's generic
# search (BFS; A* with the model's heuristic) runs them inside the sandbox; the plan is executed by the task's
# simulator. One call, no feedback. Discrete tasks with the step-wise protocol only.
name: tos
kind: tos
max_nodes: 200000       # states expanded before the search stops (reason node_limit)
search_s: 40            # seconds of search before it stops (reason time_limit)
timeout_s: 50           # the sandbox's wall clock per run, as for CSP programs
memory_mb: 4096
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
