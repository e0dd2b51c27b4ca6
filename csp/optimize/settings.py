"""The settings of `python -m csp.optimize`, validated with pydantic after Hydra composes `conf/optimize.yaml`:
the run's own settings (task, model, method, runner), the optimiser, the train/dev sizes and the
`optimize:` section (money cap, estimate, proposer, test-split comparison)."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from csp.errors import UsageError
from csp.lm import ModelConfig
from csp.run.compose import load_model_config, settings_from
from csp.run.settings import RunSettings

OPTIMIZERS = ("bootstrap", "mipro", "gepa")
# Keys of conf/optimize.yaml that are not run settings.
OWN_KEYS = ("optimizer", "train_per_tier", "dev_per_tier", "optimize")


class OptimizerConfig(BaseModel):
    """A `conf/optimizer` entry: the DSPy optimiser, its constructor parameters and extra `compile` arguments."""

    model_config = ConfigDict(extra="allow")  # the optimiser's own constructor parameters

    name: str
    compile: dict[str, Any] = Field(default_factory=dict, description="extra arguments of the optimiser's compile")
    stop_on_perfect_train: bool = Field(default=True, description="GEPA: stop once a candidate scores perfect on "
                                        "every train instance (nothing is left to reflect on)")

    def params(self) -> dict[str, Any]:
        """The optimiser's constructor parameters."""
        return dict(self.model_extra or {})


class OptimizeOptions(BaseModel):
    """The `optimize:` section of conf/optimize.yaml."""

    model_config = ConfigDict(extra="forbid")

    max_cost_usd: float | None = Field(default=None, ge=0, description="stop at this spend, across attempts")
    estimate: bool = Field(default=False, description="print the estimate of calls, tokens and dollars, then stop")
    reply_tokens: int = Field(default=800, ge=1, description="reply length the estimate assumes per call")
    proposer: str | None = Field(default=None, description="a conf/model id for MIPRO's proposer and GEPA's "
                                 "reflection; null: the task model")
    test: bool = Field(default=False, description="afterwards, evaluate the compiled and the plain program on the "
                       "test split (n, tiers, ids select its instances)")
    plain_dir: str | None = Field(default=None, description="where the plain program's test run goes; null: "
                                  "<run folder>/test_plain, in a sweep <sweep dir>/plain/<task>_<method>_<model>")


class OptimizeSettings(BaseModel):
    """Everything `python -m csp.optimize` needs, checked before the first call."""

    model_config = ConfigDict(extra="forbid")

    run: RunSettings
    optimizer: OptimizerConfig
    train_per_tier: int = Field(ge=1)
    dev_per_tier: int = Field(ge=1)
    options: OptimizeOptions = OptimizeOptions()
    proposer: ModelConfig | None = Field(default=None, description="the proposer's model config, when set apart")

    def model_roles(self) -> dict[str, ModelConfig]:
        """Each role's model config (task, check, steer)."""
        return {role: self.run.roles.get(role, self.run.model) for role in ("task", "check", "steer")}


def optimize_settings_from(cfg: Any) -> OptimizeSettings:
    """Validate the composed Hydra config of conf/optimize.yaml."""
    from omegaconf import OmegaConf

    base = OmegaConf.masked_copy(cfg, [k for k in cfg if k not in OWN_KEYS])
    run = settings_from(base)
    own = OmegaConf.to_container(OmegaConf.masked_copy(cfg, [k for k in OWN_KEYS if k in cfg]), resolve=True)
    assert isinstance(own, dict)
    options = own.get("optimize") or {}
    try:
        optimizer = OptimizerConfig.model_validate(own["optimizer"])
        if optimizer.name not in OPTIMIZERS:
            raise UsageError(f"unknown optimizer {optimizer.name!r}; choose one of: {', '.join(OPTIMIZERS)}")
        proposer_id = options.get("proposer") if isinstance(options, dict) else None
        proposer = ModelConfig.model_validate(load_model_config(str(proposer_id))) if proposer_id else None
        return OptimizeSettings(run=run, optimizer=optimizer, train_per_tier=own["train_per_tier"],
                                dev_per_tier=own["dev_per_tier"], options=OptimizeOptions.model_validate(options),
                                proposer=proposer)
    except ValidationError as exc:
        first = exc.errors()[0]
        raise UsageError(f"invalid config: {'.'.join(map(str, first['loc']))}: {first['msg']}") from None


def compose(*overrides: str) -> OptimizeSettings:
    """OptimizeSettings for command-line overrides, composed as `python -m csp.optimize` composes them."""
    from hydra import compose as hydra_compose

    from csp.run.compose import conf_composer
    from csp.run.schema import register

    register()
    with conf_composer():
        cfg = hydra_compose(config_name="optimize", overrides=list(overrides))
    return optimize_settings_from(cfg)
