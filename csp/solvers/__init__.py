"""Reference solvers shared across tasks: search, CP-SAT/LP models, motion planners."""
