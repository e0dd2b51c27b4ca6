"""Each optimisation test gets a DSPy cache of its own, so calls another test made are never answered from
it (accounting asserts exact call counts) and a resumed run sees only its own earlier calls."""

import sys
from pathlib import Path

import dspy
import pytest

# The wire tests' shipped-config table (prices, servers, key variables) is reused, not copied.
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "lm"))


@pytest.fixture(autouse=True)
def own_dspy_cache():
    previous = dspy.cache
    # In memory: a resumed attempt runs in the same process, and nothing is left on disk.
    dspy.configure_cache(enable_disk_cache=False)
    yield
    with dspy._cache_lock:
        dspy.cache = previous
