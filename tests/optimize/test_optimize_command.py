"""`python -m csp.optimize` as a user meets it: a dead provider or a rejected key end the command in one
line (exit 3 and 2), never a traceback; the estimate comes first and alone with `optimize.estimate=true`;
GEPA stops once the train set is perfect; a folder holds one optimisation and a finished one is not redone."""

import json
import logging
import math
import socket
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
from optimize_support import Model, overrides, report, run
from wire_support import WIRES

from csp.cli.run import hydra_command
from csp.errors import UsageError
from csp.optimize import cli
from csp.optimize.job import prepare
from csp.optimize.settings import compose
from csp.testing.fake_openai import FakeOpenAIServer, Reply

ORACLE = ["+task=gridworld", "model=oracle", "tiers=[1,2]", "train_per_tier=1", "dev_per_tier=1",
          "runner.concurrency=2"]


@dataclass
class Ended:
    """How the command line ended: its exit code and what it wrote on stderr."""

    returncode: int
    stderr: str


def command(capfd, monkeypatch, out: Path, *args: str) -> Ended:
    """`python -m csp.optimize ARGS hydra.run.dir=OUT`, through its own entry point (Hydra and all) in this
    process: a separate interpreter would spend most of the test importing DSPy and LiteLLM again."""
    monkeypatch.setenv("OPENAI_API_KEY", "sk-command-test")
    monkeypatch.setattr(sys, "argv", list(sys.argv))  # the entry point rewrites it for Hydra
    root = logging.getLogger()
    handlers, level = list(root.handlers), root.level  # Hydra configures logging for its job
    capfd.readouterr()
    try:
        code = hydra_command(cli.run, "optimize", [*args, f"hydra.run.dir={out}"])
    except SystemExit as exc:
        code = int(exc.code or 0)
    finally:
        root.handlers[:] = handlers
        root.setLevel(level)
    return Ended(code, capfd.readouterr().err)


def stderr_lines(proc: Ended) -> list[str]:
    """What the command said on stderr, without DSPy's progress bars, logs and the sandbox's isolation warning."""
    return [line for line in proc.stderr.splitlines()
            if line.strip() and "it/s]" not in line and "csp.sandbox" not in line and " INFO " not in line
            and " WARNING " not in line]


def free_port() -> int:
    with socket.socket() as s:  # bound, then closed: nothing listens there
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_an_unreachable_provider_ends_the_command_in_one_line_and_exit_3(tmp_path, capfd, monkeypatch):
    proc = command(capfd, monkeypatch, tmp_path / "out", *overrides("bootstrap", "gpt4o", f"http://127.0.0.1:{free_port()}/v1"))
    assert proc.returncode == 3, proc.stderr
    said = stderr_lines(proc)
    assert said[-1].startswith("stopped: connection_refused fault: connection refused by http://127.0.0.1:")
    assert f"hydra.run.dir={tmp_path / 'out'}" in said[-1]
    assert [line for line in said if line.startswith("stopped:")] == [said[-1]]
    assert "Traceback" not in proc.stderr and "HYDRA_FULL_ERROR" not in proc.stderr
    assert [a["status"] for a in json.loads((tmp_path / "out" / "progress.json").read_text())["attempts"]] == ["stopped"]


def test_a_rejected_key_ends_the_command_in_one_line_and_exit_2(tmp_path, capfd, monkeypatch):
    model = Model(down=Reply(status=401, error_type="invalid_api_key", content="Incorrect API key provided"))
    with FakeOpenAIServer(model) as server:
        proc = command(capfd, monkeypatch, tmp_path / "out", *overrides("gepa", "gpt4o", server.base_url))
    assert proc.returncode == 2, proc.stderr
    assert len(server.requests) == 1  # stopped at once: no other call, no retry
    said = stderr_lines(proc)
    assert said[-1].startswith("stopped: auth fault:") and "rejected the API key (401)" in said[-1]
    assert "$OPENAI_API_KEY" in said[-1] and "Traceback" not in proc.stderr


@pytest.mark.parametrize("optimizer", ["bootstrap", "mipro", "gepa"])
def test_the_estimate_is_one_line_from_the_optimisers_budget_and_calls_nothing(tmp_path, monkeypatch, optimizer):
    wire = WIRES["gpt4o"]
    monkeypatch.setenv(wire.key_env, "sk-estimate")
    with FakeOpenAIServer(Model()) as server:
        args = ["+task=gridworld", "model=gpt4o", f"model.api_base={server.base_url}", "tiers=[1,2]",
                "train_per_tier=2", "dev_per_tier=1", f"optimizer={optimizer}", "optimize.estimate=true"]
        outcome = run(tmp_path / "out", *args)
        assert server.requests == []
    guess = outcome.estimate
    assert outcome.status == "estimate" and outcome.line == guess.line() and "\n" not in guess.line()
    train, dev, predictors = 4, 2, 3  # csp: TaskLLM, CheckLLM, SteerLLM
    if optimizer == "gepa":
        # DSPy's light preset: n=6 candidates, trials = max(2 * (2 * predictors) * log2(6), 1.5 * 6) = 31;
        # budget = dev + 5 * 6 + 31 * 35 + ((31 + 1) // 5 + 1) * dev metric calls (GEPA.auto_budget).
        trials = int(max(2 * (2 * predictors) * math.log2(6), 1.5 * 6))
        assert trials == 31
        assert guess.rollouts.train + guess.rollouts.dev == dev + 5 * 6 + trials * 35 + ((trials + 1) // 5 + 1) * dev
    elif optimizer == "mipro":
        # Light: 31 trials (instructions and demos of 3 predictors), each over the whole dev set (under 50
        # instances, no minibatches) after the default program's; 4 bootstrapped demo sets over train.
        assert (guess.rollouts.dev, guess.rollouts.train) == (dev * (31 + 1), (6 - 2) * train)
    else:
        assert (guess.rollouts.train, guess.rollouts.proposer_calls) == (train, 0)
    assert guess.rollouts.around == 2 * dev and guess.calls == guess.rollouts.total * predictors + \
        guess.rollouts.proposer_calls
    # The task model proposes too: every token at gpt4o's prices.
    assert guess.cost_usd == pytest.approx(guess.tokens_in * wire.price_in + guess.tokens_out * wire.price_out)


def test_gepa_stops_once_a_candidate_is_perfect_on_the_train_set(tmp_path):
    lines: list[str] = []
    outcome = run(tmp_path / "out", *ORACLE, "optimizer=gepa", echo=lines.append)  # auto: light
    assert outcome.status == "finished" and outcome.dev_after == 1.0
    assert any(line.startswith("gepa stopped early") for line in lines)
    data = report(tmp_path / "out")
    task = {c["phase"]: c["usage"]["calls"] for c in data["usage"]["cells"] if c["role"] == "task"}
    # The oracle is perfect from the start: GEPA scores the seed on dev, rolls out one minibatch of train,
    # finds nothing to reflect on, and stops; light's budget was over a thousand rollouts.
    assert task["reflecting"] == 3 and task["evaluating"] == 2
    assert data["estimate"]["rollouts"]["train"] > 1000 and data["is_oracle"]
    assert data["usage"]["total"]["cost_usd"] == 0 and "oracle" in data["proposer"]


def test_a_folder_holds_one_optimisation_and_a_finished_one_is_not_redone(tmp_path):
    out = tmp_path / "out"
    first = run(out, *ORACLE, "optimizer=bootstrap")
    assert first.status == "finished"
    again = run(out, *ORACLE, "optimizer=bootstrap")
    assert again.status == "finished" and again.text == first.text
    assert len(report(out)["attempts"]) == 1
    with pytest.raises(UsageError, match="holds another optimisation .optimizer"):
        prepare(compose(*ORACLE, "optimizer=bootstrap", "optimizer.max_bootstrapped_demos=1"), out)
    # What may change between attempts: the cap, the estimate, the runner.
    prepare(compose(*ORACLE, "optimizer=bootstrap", "optimize.max_cost_usd=1", "runner.concurrency=1"), out)
