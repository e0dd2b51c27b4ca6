"""Test-wide settings: DSPy's disk cache in a fresh temporary folder, and reproducible property tests."""

import os
import tempfile

# Set before dspy is imported anywhere: its disk cache must never land in HOME during tests.
if "DSPY_CACHEDIR" not in os.environ:
    os.environ["DSPY_CACHEDIR"] = tempfile.mkdtemp(prefix="csp-dspy-cache-")

# Property tests draw the same examples on every run, so a CI result can be reproduced exactly;
# HYPOTHESIS_PROFILE=explore draws fresh ones to hunt for new counterexamples.
from hypothesis import settings  # noqa: E402

settings.register_profile("reproducible", derandomize=True, database=None)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "reproducible"))
