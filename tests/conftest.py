"""Test-wide settings: keep DSPy's cache and Hydra's outputs out of HOME and the checkout."""

import os
import tempfile

# Set before dspy is imported anywhere: its disk cache must never land in HOME during tests.
_CACHE = tempfile.mkdtemp(prefix="csp-dspy-cache-")
os.environ.setdefault("DSPY_CACHEDIR", _CACHE)
os.environ.setdefault("CSP_TEST", "1")
