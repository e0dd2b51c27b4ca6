"""Ctrl-C on a real run: one line saying what finished and the command that resumes it, exit 130, and
every finished instance kept."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from csp.run.results import ResultsFile

ROOT = Path(__file__).resolve().parents[2]


def _as_in_a_terminal() -> None:
    """SIGINT as a terminal's foreground job has it: a suite started in the background (`nohup ... &`) has it
    ignored, and a child inherits that, so its Ctrl-C would never arrive."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.slow  # a real `python -m csp` in a subprocess, interrupted once it has recorded an instance
def test_ctrl_c_is_one_line_with_the_resume_command_and_exit_130(tmp_path: Path) -> None:
    args = ["+task=gridworld", "n=40", "runner.concurrency=1", "runner.progress=false", f"hydra.run.dir={tmp_path}"]
    proc = subprocess.Popen([sys.executable, "-m", "csp", *args], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True, preexec_fn=_as_in_a_terminal)
    results = tmp_path / "results.jsonl"
    deadline = time.monotonic() + 240
    while (not results.exists() or not results.read_text().strip()) and proc.poll() is None \
            and time.monotonic() < deadline:
        time.sleep(0.05)
    assert proc.poll() is None, proc.communicate()[1]
    os.killpg(proc.pid, signal.SIGINT)  # what the terminal sends the foreground process group
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    [line] = [line for line in err.splitlines() if line.startswith("interrupted")]
    assert err.rstrip().endswith(line)
    finished = len(ResultsFile(results).read())
    assert 1 <= finished < 40 and f"interrupted: {finished} of 40 instances finished" in line
    assert line.endswith(f"resume with: python -m csp {' '.join(args[:-1])} hydra.run.dir={tmp_path}")
