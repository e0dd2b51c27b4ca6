"""Command-line entry points: run, tasks, bench and report."""
