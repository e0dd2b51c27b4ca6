"""The Hydra job of `python -m csp.optimize`: settings in, one optimisation (and, with `optimize.test`,
its test-split comparison) out; a usage mistake is one line and exit 2, a provider fault one line and
exit 3, as for runs: the same command resumes (2 when every further call would fail the same way), never
a traceback."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

from csp.errors import UsageError


def run(cfg: Any) -> float:
    """The Hydra job; returns the dev success after compilation (0 when it was not measured)."""
    from hydra.core.hydra_config import HydraConfig

    from csp.lm import MissingAPIKey
    from csp.optimize.job import optimise, prepare
    from csp.optimize.settings import optimize_settings_from
    from csp.tasks.store import SpecError

    out_dir = Path(HydraConfig.get().runtime.output_dir)
    try:
        settings = optimize_settings_from(cfg)
        prepared = prepare(settings, out_dir)
    except (UsageError, MissingAPIKey, SpecError, ValueError, KeyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        raise SystemExit(2) from None
    outcome = optimise(prepared)
    if outcome.status == "estimate":
        return 0.0
    if outcome.stop is not None:
        _close_progress_bars()  # an optimiser's bar left open by the stop would run into the line
        print(outcome.line, file=sys.stderr)
        if outcome.stop.reason == "fault":  # the one line is all: the files keep the rest
            raise SystemExit(outcome.exit_code)
    print(outcome.text)
    if settings.options.test and outcome.status == "finished" and outcome.program:
        from hydra.types import RunMode

        from csp.optimize.testsplit import compare_on_test

        hydra = HydraConfig.get()
        sweep = Path(hydra.sweep.dir) if hydra.mode == RunMode.MULTIRUN else None
        print(compare_on_test(prepared, Path(outcome.program), sweep))
    return outcome.dev_after or 0.0


def _close_progress_bars() -> None:
    import tqdm

    for bar in list(getattr(tqdm.tqdm, "_instances", [])):
        bar.close()
