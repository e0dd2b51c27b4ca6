"""csp inside other evaluation harnesses (each an optional extra)."""
