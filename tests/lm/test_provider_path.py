"""The real provider path: dspy.LM through LiteLLM over HTTP to a loopback OpenAI-compatible server."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from csp.testing.fake_openai import FakeOpenAIServer, Reply, oracle_responder

ROOT = Path(__file__).resolve().parents[2]


def run_csp(args: list[str], env_extra: dict | None = None, timeout: int = 300) -> subprocess.CompletedProcess:
    env = {**os.environ, **(env_extra or {})}
    return subprocess.run([sys.executable, "-m", "csp", *args], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=timeout)


def local(server: FakeOpenAIServer, out: Path, *extra: str) -> list[str]:
    return ["+task=gridworld", "model=local", f"model.api_base={server.base_url}", "model.name=openai/test-model",
            "ids=[t1_00]", f"hydra.run.dir={out}", "runner.progress=false", *extra]


def read_results(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]


def test_one_instance_end_to_end_over_http(tmp_path):
    with FakeOpenAIServer(oracle_responder("gridworld")) as server:
        proc = run_csp(local(server, tmp_path))
    assert proc.returncode == 0, proc.stderr
    [record] = read_results(tmp_path)
    assert record["success_strict"] and record["model"] == "local" and not record["is_oracle"]
    assert record["lm_calls"] == 3 and record["tokens_in"] == 300  # TaskLLM, CheckLLM, SteerLLM
    assert len(server.requests) == 3
    assert all(r["model"] == "test-model" and r["temperature"] == 0.0 for r in server.requests)
    transcript = json.loads((tmp_path / "transcripts" / "t1_00.json").read_text())
    assert [c["role"] for c in transcript["calls"]] == ["task", "check", "steer"]


def test_rate_limit_and_server_error_are_retried(tmp_path):
    queue = [Reply(status=429, headers={"Retry-After": "0"}, content="slow down"),
             Reply(status=500, headers={"Retry-After": "0"}, content="boom")]
    with FakeOpenAIServer(oracle_responder("gridworld"), queue=queue) as server:
        proc = run_csp(local(server, tmp_path, "method.max_rounds=1"))
    assert proc.returncode == 0, proc.stderr
    [record] = read_results(tmp_path)
    assert record["success_strict"] and record["error"] is None
    assert len(server.requests) == 3  # two failures, then the answer


def test_persistent_faults_and_stalls_become_a_recorded_failure(tmp_path):
    stall = [Reply(delay_s=5, content="too late")] * 3
    with FakeOpenAIServer(queue=stall) as server:
        proc = run_csp(local(server, tmp_path, "model.timeout_s=1", "model.num_retries=1", "ids=[t1_00,t1_01]",
                             "runner.concurrency=1"))
        records = read_results(tmp_path)
    assert len(records) == 2  # the run went on after the first failure
    # A stalled provider is an infrastructure fault: recorded, not a result, and the run says so and fails.
    assert all(not r["success_strict"] and r["fault"]["kind"] == "infrastructure" for r in records)
    # The first stalls past its timeout; the second meets the server's 500 once its script has run out.
    [first, second] = sorted(records, key=lambda r: r["instance_id"])
    assert first["strict"]["code"] == "timeout" and "no reply from http://127.0.0.1" in first["error"]
    assert second["strict"]["code"] == "server_error" and "answered 500 after 1 retry" in second["error"]
    assert proc.returncode == 3, proc.stderr
    assert "not evaluated" in proc.stderr.strip().splitlines()[-1] and "Traceback" not in proc.stderr


def test_no_secret_is_written_anywhere(tmp_path):
    secret = "sk-test-9f8e7d6c5b4a-never-write-me"
    with FakeOpenAIServer(oracle_responder("gridworld")) as server:
        proc = run_csp(local(server, tmp_path, "model.api_key_env=CSP_TEST_PROVIDER_KEY", "method.max_rounds=1"),
                       env_extra={"CSP_TEST_PROVIDER_KEY": secret})
        assert proc.returncode == 0, proc.stderr
        assert any(secret in v for h in server.headers_seen for k, v in h.items() if k.lower() == "authorization")  # the key was used
    for path in tmp_path.rglob("*"):
        if path.is_file():
            assert secret not in path.read_text(errors="replace"), path
    assert "CSP_TEST_PROVIDER_KEY" in (tmp_path / ".hydra" / "config.yaml").read_text()
    assert secret not in proc.stdout + proc.stderr


@pytest.mark.parametrize("args, message", [
    (["model=oracle"], "no task chosen: add +task=NAME"),
    (["+task=chess"], "unknown task 'chess'"),
    (["+task=gridworld", "model=gpt5"], "unknown model 'gpt5'"),
    (["+task=gridworld", "method=magic"], "unknown method 'magic'"),
    (["+task=gridworld", "n=="], "malformed override"),
    (["+task=gridworld", "n=zero"], "invalid config: n"),
    (["+task=gridworld", "ids=[t99_99]"], "unknown instance ids: t99_99"),
    # The model preflight, before any instance: a temperature the model does not accept.
    (["+task=gridworld", "model=claude", "model.temperature=0.5"],
     "model.temperature=0.5 is not accepted by anthropic/claude-sonnet-5-5"),
])
def test_bad_input_is_one_line_and_exit_code_2(tmp_path, args, message):
    # A key is set, so the check a case is about is reached (a missing key is refused before the preflight).
    proc = run_csp([*args, f"hydra.run.dir={tmp_path}"], env_extra={"ANTHROPIC_API_KEY": "sk-unused"}, timeout=120)
    assert proc.returncode == 2, proc.stderr
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and message in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr


def test_missing_key_names_the_variable(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "OPENAI_API_KEY"}
    proc = subprocess.run([sys.executable, "-m", "csp", "+task=gridworld", "model=gpt4o",
                           f"hydra.run.dir={tmp_path}"], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == ["error: model 'gpt4o' needs an API key: set the environment "
                                                "variable OPENAI_API_KEY"]
    assert not (tmp_path / "results.jsonl").exists()



def test_each_role_can_take_its_own_model(tmp_path):
    """`model.steer=NAME` gives SteerLLM another model config; its key is checked before any work."""
    from hydra import compose, initialize_config_dir

    from csp.cli.run import CONF_DIR, settings_from
    from csp.run.schema import register

    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose(config_name="config", overrides=["+task=gridworld", "model=oracle", "model.steer=gpt4o"])
    settings = settings_from(cfg)
    assert settings.model.id == "oracle" and set(settings.roles) == {"steer"}
    assert settings.roles["steer"].name == "openai/gpt-4o-2024-08-06"
    env = {k: v for k, v in os.environ.items() if k != "OPENAI_API_KEY"}
    proc = subprocess.run([sys.executable, "-m", "csp", "+task=gridworld", "model=oracle", "model.steer=gpt4o",
                           f"hydra.run.dir={tmp_path}"], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2
    assert "model 'gpt4o' needs an API key: set the environment variable OPENAI_API_KEY" in proc.stderr
