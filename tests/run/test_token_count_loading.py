"""The paper reading's token count is loaded once per process before the first instance, without LiteLLM."""

from __future__ import annotations

import subprocess
import sys

from csp.run.evaluate import Evaluator
from csp.testing.settings import settings_for

SAMPLE = "print('plan')\n<<<[{\"box\": \"box_1\", \"place\": [1.5, 2.25]}]>>> Ünïcödé 🙂"
# What the released count_total_tokens counts for SAMPLE (cl100k_base, loaded the way LiteLLM loads it).
RELEASED_COUNT = 37

_PROBE = f"""
import sys
from csp.published.paper import reading
seconds = reading.load_token_count()
print(reading.count_tokens({SAMPLE!r}), "litellm" in sys.modules, round(seconds, 3) >= 0)
"""


def test_the_token_count_loads_without_importing_litellm_and_counts_as_released():
    """A fresh process counts with the bundled encoding and never imports LiteLLM (16-47 s on a loaded machine)."""
    out = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True, check=True, timeout=60)
    count, litellm_loaded, timed = out.stdout.split()
    assert litellm_loaded == "False" and timed == "True"
    assert int(count) == RELEASED_COUNT


def test_a_task_with_a_released_checker_loads_the_count_before_its_first_instance():
    """The evaluator names what it loaded up front and how long it took; a task without one loads nothing."""
    with_reading = Evaluator(settings_for("+task=blocksworld", "model=oracle", "n=1"))
    assert "paper token count" in with_reading.loaded_s and with_reading.loaded_s["paper token count"] >= 0
    without = Evaluator(settings_for("+task=path_racecars", "model=oracle", "n=1"))
    assert without.loaded_s == {}
