"""Headless Chromium for the HTML report tests: the DOM of a page after the browser has loaded it."""

from __future__ import annotations

import shutil
import subprocess
import tempfile

import pytest

INSTALL = "apt-get install -y chromium"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def chromium() -> str:
    """The Chromium binary; a missing browser fails the test (CI installs it), it never skips."""
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    pytest.fail(f"headless Chromium is needed for the HTML report test: {INSTALL}", pytrace=False)


def dump_dom(url: str, timeout_s: float = 90.0) -> str:
    """The serialised DOM of `url` as Chromium renders it (fresh profile, no network services)."""
    with tempfile.TemporaryDirectory(prefix="csp-chromium-") as profile:
        done = subprocess.run([chromium(), *FLAGS, f"--user-data-dir={profile}", "--dump-dom", url],
                              capture_output=True, text=True, timeout=timeout_s)
    if done.returncode != 0 or "<html" not in done.stdout:
        pytest.fail(f"chromium could not load {url}: exit {done.returncode}: {done.stderr[-500:]}", pytrace=False)
    return done.stdout
