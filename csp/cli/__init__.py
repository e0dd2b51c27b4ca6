"""Command lines: run, tasks (with `new`, the task scaffold), bench and report."""
