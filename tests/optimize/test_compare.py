"""Optimisers compared: each compiled program beside the plain method on the test split, and the table
`experiment=optimizers` writes (with the oracle, offline, labelled as the oracle)."""

from pathlib import Path

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from optimize_support import OPTIMIZER_OVERRIDES

from csp.conf import CONF_DIR
from csp.optimize import compare
from csp.optimize.job import optimise, prepare
from csp.optimize.settings import OPTIMIZERS
from csp.optimize.settings import compose as compose_settings
from csp.optimize.testsplit import compare_on_test
from csp.run.schema import register

ORACLE = ["+task=gridworld", "model=oracle", "tiers=[1]", "train_per_tier=1", "dev_per_tier=1",
          "runner.concurrency=2", "runner.progress=false", "n=2", "optimize.test=true"]


def test_each_optimiser_is_compared_with_the_plain_method_on_the_test_split(tmp_path):
    sweep = tmp_path / "sweep"
    for number, optimizer in enumerate(OPTIMIZERS):
        # GEPA at its light preset: with the oracle it stops after one minibatch (the train set is perfect).
        budget = ["optimizer=gepa"] if optimizer == "gepa" else OPTIMIZER_OVERRIDES[optimizer]
        prepared = prepare(compose_settings(*ORACLE, *budget),
                           sweep / f"{number}_gridworld_{optimizer}_oracle", echo=lambda _: None)
        outcome = optimise(prepared, echo=lambda _: None)
        assert outcome.status == "finished" and outcome.program
        compare_on_test(prepared, Path(outcome.program), sweep)
    # The plain method ran once, in the folder the three jobs share; each compiled program on its own.
    assert [p.name for p in (sweep / "plain").iterdir()] == ["gridworld_csp_oracle"]
    rows = compare.rows(sweep)
    assert [r.optimizer for r in rows] == list(OPTIMIZERS)
    for row in rows:
        assert (row.test_plain, row.test_compiled) == (1.0, 1.0) and row.oracle and row.cost_usd == 0
        assert row.cost_ratio is None and row.calls_ratio is not None and row.calls > 0
        assert row.provenance.startswith(f"compiled by {row.optimizer} on gridworld/train for csp with oracle")
    text = compare.markdown(rows)
    assert text.count("| gridworld |") == 3 and text.count(compare.ORACLE_LABEL) == 3
    assert "— (oracle: $0)" in text and "not LLM results" in text
    assert compare.main([str(sweep)]) == 0 and (sweep / compare.COMPARISON_FILE).read_text() == text


def test_the_experiment_sweeps_the_three_optimisers_with_the_test_split_and_writes_the_table():
    register()  # the model schema every model config extends, whichever test of the worker ran before
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            cfg = compose(config_name="optimize", overrides=["experiment=optimizers"], return_hydra_config=True)
    finally:
        GlobalHydra.instance().clear()
    params = cfg.hydra.sweeper.params
    assert params["optimizer"].split(",") == list(OPTIMIZERS) and params["+task"]
    assert str(params["optimize.test"]).lower() == "true"
    target = cfg.hydra.callbacks.compare._target_
    assert target == f"{compare.WriteComparison.__module__}.{compare.WriteComparison.__name__}"
