"""Optimisers compared (`experiment=optimizers`): per task and optimiser, dev before and after, the test
split's success of the plain and the compiled program with their cost ratio, what the optimisation cost
in calls and dollars, wall times, and the program's provenance; oracle rows are labelled as the oracle.

`python -m csp.optimize.compare SWEEP_DIR [-o FILE]` writes it for any folder of optimisation runs; the
experiment writes `optimizers.md` in its sweep folder when the sweep ends (a Hydra callback).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from pydantic import BaseModel

COMPARISON_FILE = "optimizers.md"
ORACLE_LABEL = "oracle (reference solver, not an LLM)"


class Row(BaseModel):
    """One optimisation run of the comparison."""

    task: str
    optimizer: str
    model: str
    oracle: bool
    status: str
    dev_before: float | None
    dev_after: float | None
    test_plain: float | None
    test_compiled: float | None
    cost_ratio: float | None
    calls_ratio: float | None
    calls: int
    cached_calls: int
    cost_usd: float
    optimise_seconds: float
    test_seconds: float | None
    provenance: str
    folder: str

    @classmethod
    def of(cls, folder: Path, report: dict[str, Any]) -> Row:
        from csp.provenance import ProgramProvenance

        test = report.get("test") or {}
        usage = report["usage"]["total"]
        provenance = ProgramProvenance.model_validate(report["provenance"]).describe()
        if report.get("stopped"):
            provenance += f" ({report['stopped']})"
        return cls(task=report["task"], optimizer=report["optimizer"]["name"], model=report["model"],
                   oracle=bool(report["is_oracle"]), status=report["status"], dev_before=report["dev_before"],
                   dev_after=report["dev_after"],
                   test_plain=test["plain"]["success"] if test else None,
                   test_compiled=test["compiled"]["success"] if test else None,
                   cost_ratio=test.get("cost_ratio"), calls_ratio=test.get("calls_ratio"),
                   calls=usage["calls"], cached_calls=usage["cached_calls"], cost_usd=usage["cost_usd"],
                   optimise_seconds=report["seconds"], test_seconds=test.get("wall_seconds"),
                   provenance=provenance, folder=str(folder))


def rows(root: Path) -> list[Row]:
    """Every optimisation run under a folder (each holds an optimize.json), by task then optimiser."""
    from csp.optimize.settings import OPTIMIZERS

    found = [Row.of(path.parent, json.loads(path.read_text())) for path in sorted(root.rglob("optimize.json"))]
    order = {name: i for i, name in enumerate(OPTIMIZERS)}
    return sorted(found, key=lambda r: (r.task, r.model, order.get(r.optimizer, len(order)), r.folder))


def _pct(value: float | None) -> str:
    return "—" if value is None else f"{100 * value:.1f}%"


def _ratio(value: float | None, oracle: bool) -> str:
    if value is None:
        return "— (oracle: $0)" if oracle else "—"
    return f"{value:.2f}x"


def markdown(found: list[Row]) -> str:
    """The comparison table, with a note on oracle rows."""
    head = ("| task | optimizer | model | dev before | dev after | test plain | test compiled | cost ratio | "
            "calls ratio | optimisation calls | optimisation $ | optimise s | test s | program provenance |\n"
            "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n")
    lines = []
    for r in found:
        model = (ORACLE_LABEL if r.model == "oracle" else f"{r.model} (oracle roles)") if r.oracle else r.model
        cached = f" (+{r.cached_calls:,} cached)" if r.cached_calls else ""
        test_s = "—" if r.test_seconds is None else f"{r.test_seconds:.1f}"
        lines.append(f"| {r.task} | {r.optimizer}{'' if r.status == 'finished' else ' (' + r.status + ')'} | "
                     f"{model} | {_pct(r.dev_before)} | {_pct(r.dev_after)} | {_pct(r.test_plain)} | "
                     f"{_pct(r.test_compiled)} | {_ratio(r.cost_ratio, r.oracle)} | {_ratio(r.calls_ratio, False)} | "
                     f"{r.calls:,}{cached} | ${r.cost_usd:.4f} | {r.optimise_seconds:.1f} | {test_s} | {r.provenance} |")
    note = ("\nRows marked oracle were answered by the reference solver: their scores check the plumbing and "
            "are not LLM results; their calls are counted and cost $0.\n" if any(r.oracle for r in found) else "")
    return "# Prompt optimisers compared\n\n" + head + "\n".join(lines) + "\n" + note


def write(root: Path, out: Path | None = None) -> Path:
    """Write the comparison of the runs under `root` (default: root/optimizers.md)."""
    target = out or root / COMPARISON_FILE
    target.write_text(markdown(rows(root)))
    return target


class WriteComparison(Callback):
    """Hydra callback: at the end of the sweep, the comparison of its runs in `<sweep dir>/optimizers.md`."""

    def on_multirun_end(self, config: Any, **kwargs: Any) -> None:
        root = Path(str(config.hydra.sweep.dir))
        if root.exists():
            print(f"comparison: {write(root)}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m csp.optimize.compare", description=__doc__.split("\n\n")[0])
    parser.add_argument("root", type=Path, help="a sweep folder of `python -m csp.optimize -m ...` (or any folder "
                        "of optimisation runs)")
    parser.add_argument("-o", "--out", type=Path, default=None, help="where to write (default: ROOT/optimizers.md)")
    args = parser.parse_args(argv)
    if not any(args.root.rglob("optimize.json")):
        print(f"error: no optimisation runs (optimize.json) under {args.root}")
        return 2
    path = write(args.root, args.out)
    print(path.read_text())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
