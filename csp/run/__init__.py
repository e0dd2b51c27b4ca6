"""A run: its settings and schema, the evaluation of instances, scheduling, results and summary."""
