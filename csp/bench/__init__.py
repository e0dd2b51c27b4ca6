"""Benchmarks that print figures: one module per topic, each with `main(argv) -> int`."""
