"""Test-wide settings: keep DSPy's cache and Hydra's outputs out of HOME and the checkout."""

import os
import tempfile

# Set before dspy is imported anywhere: its disk cache must never land in HOME during tests.
_CACHE = tempfile.mkdtemp(prefix="csp-dspy-cache-")
os.environ.setdefault("DSPY_CACHEDIR", _CACHE)
os.environ.setdefault("CSP_TEST", "1")

# Property tests draw the same examples on every run, so a CI result can be reproduced exactly;
# HYPOTHESIS_PROFILE=explore draws fresh ones to hunt for new counterexamples.
from hypothesis import settings  # noqa: E402

settings.register_profile("reproducible", derandomize=True, database=None)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "reproducible"))
