"""Where the Hydra `conf/` tree is, and which keys of a `conf/method` entry are not the method's settings."""

from __future__ import annotations

import os
from pathlib import Path

# The project's own config tree: Hydra composes every run from it.
CONF_DIR = Path(__file__).resolve().parents[1] / "conf"

# Keys of a conf/method entry that describe the run, not the method's behaviour nor its constructor: the
# config's name, the implementation it selects, the loaded program (labelled by its own tag) and the
# permission to load an oracle-compiled program. The methods strip them before construction, labels skip them.
RUN_KEYS = frozenset({"name", "kind", "program", "allow_oracle_program"})


def conf_root() -> Path:
    """The Hydra `conf/` folder a run reads `task/<name>.yaml` from and an import writes to: `$CSP_CONF_DIR`, else the project's."""
    env = os.environ.get("CSP_CONF_DIR")
    return Path(env) if env else CONF_DIR
