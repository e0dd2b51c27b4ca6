"""LiteLLM never fetches its catalogues: the settings that keep it offline are set by one explicit call,
and a user's own choice is kept."""

import os
import subprocess
import sys

from csp.lm import keep_litellm_offline, offline_litellm

OFFLINE = {"LITELLM_LOCAL_MODEL_COST_MAP": "True", "LITELLM_OFFLINE_MODE": "true"}


def test_the_call_sets_both_settings_when_unset(monkeypatch):
    for name in OFFLINE:
        monkeypatch.delenv(name, raising=False)
    keep_litellm_offline()
    assert {name: os.environ.get(name) for name in OFFLINE} == OFFLINE


def test_a_users_own_setting_wins(monkeypatch):
    monkeypatch.setenv("LITELLM_LOCAL_MODEL_COST_MAP", "False")
    monkeypatch.delenv("LITELLM_OFFLINE_MODE", raising=False)
    litellm = offline_litellm()

    assert os.environ["LITELLM_LOCAL_MODEL_COST_MAP"] == "False" and os.environ["LITELLM_OFFLINE_MODE"] == "true"
    assert litellm.suppress_debug_info  # its exceptions print no help banners


def test_importing_the_lm_layer_leaves_the_environment_alone():
    env = {k: v for k, v in os.environ.items() if k not in OFFLINE}
    code = "import os; before = dict(os.environ); import csp.lm; print(before == dict(os.environ))"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert out.stdout.strip() == "True", out.stderr
