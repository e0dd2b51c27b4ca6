"""What made a result: each role's model, the compiled program a run loaded and where it came from.

Rule 3 of the benchmark (labels are the truth) lives here: a run is an oracle run when any role is
the oracle, and a compiled program records the models that compiled it, so a program whose demos
came from the reference solver never enters a run of real models unnoticed.
"""

from __future__ import annotations

import hashlib
import json
from datetime import datetime
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from pydantic import BaseModel, Field, ValidationError

from csp.conf import CONF_DIR

if TYPE_CHECKING:  # this module stays light: reports and the sandbox's callers read it without DSPy
    import dspy

    from csp.lm import ModelConfig

# The model roles a method's predictors are served by (each method declares which predictor plays which).
Role = Literal["task", "check", "steer"]
ROLE_NAMES: tuple[Role, ...] = ("task", "check", "steer")
ALLOW_ORACLE_PROGRAM = "method.allow_oracle_program=true"


class ProgramError(ValueError):
    """A `method.program` that cannot or may not be loaded; shown in one line, exit 2."""


class RoleModel(BaseModel):
    """The model one role (task, check, steer) was served by."""

    id: str = Field(description="the model config id, e.g. gpt4o, local, oracle")
    name: str = Field(description="the model string the provider was called with")
    oracle: bool = Field(description="true when the role was answered by the reference solver")

    @property
    def tag(self) -> str:
        """The model as reports name it: its config id, with the model string when it is not the id's own."""
        if self.oracle:
            return "oracle"
        default = _default_model_name(self.id)
        return self.id if default in (None, self.name) else f"{self.id}[{self.name}]"


@cache
def _default_model_name(model_id: str) -> str | None:
    import yaml

    path = CONF_DIR / "model" / f"{model_id}.yaml"
    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, ValueError):
        return None
    return str(data.get("name")) if isinstance(data, dict) and data.get("name") else None


def role_models(roles: dict[str, ModelConfig]) -> dict[str, RoleModel]:
    """Each role's model from the run's resolved model configs (csp.lm.ModelConfig)."""
    from csp.lm import provider_of  # here, not at the top: this module stays light

    return {role: RoleModel(id=cfg.id, name=cfg.name, oracle=provider_of(cfg).answers_from_reference)
            for role, cfg in roles.items()}


def oracle_roles(roles: dict[str, RoleModel]) -> list[str]:
    """The roles the reference solver answered, in role order."""
    return [role for role in ROLE_NAMES if role in roles and roles[role].oracle]


def assignment(roles: dict[str, RoleModel]) -> str:
    """The role assignment as one label: the model when every role has it, else each role's model."""
    tags = [roles[r].tag for r in ROLE_NAMES if r in roles]
    if tags and all(t == tags[0] for t in tags):
        return tags[0]
    return ", ".join(f"{r}={roles[r].tag}" for r in ROLE_NAMES if r in roles)


def roles_from_config(model: dict[str, Any], *, main_is_oracle: bool | None = None) -> dict[str, RoleModel]:
    """Each role's model from an old run's `.hydra/config.yaml` model section (before records kept roles)."""
    main_id = str(model.get("id") or "unknown")
    oracle = model.get("provider") == "oracle" or main_id == "oracle"
    main = RoleModel(id=main_id, name=str(model.get("name") or _default_model_name(main_id) or main_id),
                     oracle=bool(main_is_oracle) if main_is_oracle is not None else oracle)
    roles: dict[str, RoleModel] = {}
    for role in ROLE_NAMES:
        other = model.get(role)
        if not other:
            roles[role] = main
            continue
        name = _default_model_name(str(other)) or str(other)
        roles[role] = RoleModel(id=str(other), name=name, oracle=str(other) == "oracle" or _is_oracle_id(str(other)))
    return roles


@cache
def _is_oracle_id(model_id: str) -> bool:
    import yaml

    try:
        data = yaml.safe_load((CONF_DIR / "model" / f"{model_id}.yaml").read_text())
    except (OSError, ValueError):
        return False
    return isinstance(data, dict) and data.get("provider") == "oracle"


# -- compiled programs ----------------------------------------------------------------------------
class ProgramProvenance(BaseModel):
    """How `python -m csp.optimize` made a program.json: stored in it under `provenance`."""

    task: str
    method: str = Field(description="the method's label when it was compiled")
    split: str = Field(description="the split the optimiser compiled against (its demos come from it)")
    dev_split: str = "dev"
    train_ids: list[str] = Field(default_factory=list)
    dev_ids: list[str] = Field(default_factory=list)
    roles: dict[str, RoleModel]
    proposer: str = Field(description="the model that proposed instructions or reflected (MIPRO, GEPA)")
    optimizer: str
    optimizer_config: dict[str, Any] = Field(default_factory=dict)
    created: datetime
    dev_before: float | None = None
    dev_after: float | None = None
    started_from: LoadedProgram | None = Field(default=None, description="the program compilation started from "
                                               "(its demos may survive into this one)")

    @property
    def oracle_roles(self) -> list[str]:
        """The roles the oracle played here or in the compilation this one started from."""
        inherited = self.started_from.provenance.oracle_roles \
            if self.started_from and self.started_from.provenance else []
        return [r for r in ROLE_NAMES if r in oracle_roles(self.roles) or r in inherited]

    @property
    def unrecorded(self) -> bool:
        """True when some program in its history does not record how it was made."""
        start = self.started_from
        return start is not None and (start.provenance is None or start.provenance.unrecorded)

    def describe(self) -> str:
        """One line: which optimiser compiled the program, on what, for which method and models, when."""
        when = self.created.strftime("%Y-%m-%d %H:%M UTC")
        start = f", starting from {self.started_from.path}" if self.started_from else ""
        return (f"compiled by {self.optimizer} on {self.task}/{self.split} for {self.method} with "
                f"{assignment(self.roles)} on {when}{start}")


class LoadedProgram(BaseModel):
    """A compiled program a run loads: its path, content hash and provenance (None: not recorded)."""

    path: str
    sha256: str
    provenance: ProgramProvenance | None = None

    @property
    def tag(self) -> str:
        """How the method label names the program: the optimiser and the file's content hash."""
        how = self.provenance.optimizer if self.provenance else "unknown"
        return f"{how}@{self.sha256[:8]}"

    def describe(self) -> str:
        """One line: the program's path, content hash and how it was made."""
        how = self.provenance.describe() if self.provenance else "provenance not recorded (compiled before it was)"
        return f"`{self.path}` (sha256 {self.sha256[:12]}): {how}"


ProgramProvenance.model_rebuild()


def read_program(path: str | Path) -> tuple[LoadedProgram, dict[str, Any]]:
    """The program file's description and its DSPy state; ProgramError when it is not a compiled program."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ProgramError(f"method.program: cannot read {path}: {exc.strerror or exc}") from None
    if path.suffix != ".json":
        raise ProgramError(f"method.program: {path} is not a compiled program (expected the program.json "
                           "python -m csp.optimize writes)")
    try:
        state = json.loads(raw)
    except ValueError:
        raise ProgramError(f"method.program: {path} is not JSON, so not a compiled program") from None
    metadata = state.get("metadata") if isinstance(state, dict) else None
    if not isinstance(metadata, dict) or "dependency_versions" not in metadata:
        hint = " (optimize.json is the optimiser's report; load the program.json beside it)" \
            if path.name == "optimize.json" else ""
        raise ProgramError(f"method.program: {path} is not a compiled program: it has no DSPy program "
                           f"state{hint}")
    provenance = None
    if state.get("provenance") is not None:
        try:
            provenance = ProgramProvenance.model_validate(state["provenance"])
        except ValidationError as exc:
            first = exc.errors()[0]
            raise ProgramError(f"method.program: {path} has unreadable provenance "
                               f"({'.'.join(map(str, first['loc']))}: {first['msg']})") from None
    return LoadedProgram(path=str(path), sha256=hashlib.sha256(raw).hexdigest(), provenance=provenance), state


def check_program_roles(loaded: LoadedProgram, roles: dict[str, RoleModel], *, allow: bool) -> None:
    """Refuse a program compiled with the oracle (or of unknown making) in a run where a real model plays a role."""
    real = [r for r in ROLE_NAMES if r in roles and not roles[r].oracle]
    if allow or not real:
        return
    if loaded.provenance is None or loaded.provenance.unrecorded:
        raise ProgramError(f"method.program: {loaded.path} does not record how it (or the program it started from) "
                           f"was compiled, so its demos may "
                           f"come from the oracle; re-compile it with python -m csp.optimize, or force with "
                           f"{ALLOW_ORACLE_PROGRAM}")
    if loaded.provenance.oracle_roles:
        raise ProgramError(f"method.program: {loaded.path} was compiled with the oracle as "
                           f"{', '.join(loaded.provenance.oracle_roles)} (its demos come from the reference solver) "
                           f"and this run's {', '.join(real)} role(s) are real models; force with "
                           f"{ALLOW_ORACLE_PROGRAM}")


def load_program(program: dspy.Module, path: str | Path) -> LoadedProgram:
    """Load a compiled program's state into `program` (a dspy.Module) after checking it fits the method."""
    loaded, state = read_program(path)
    expected = [name for name, _ in program.named_parameters()]
    missing = [name for name in expected if not isinstance(state.get(name), dict) or "demos" not in state[name]]
    if missing:
        present = sorted(k for k, v in state.items() if isinstance(v, dict) and "demos" in v)
        raise ProgramError(f"method.program: {path} is not a program of this method: it has "
                           f"{', '.join(present) or 'no predictors'}, the method needs {', '.join(expected)}")
    try:
        program.load_state(state)
    except Exception as exc:  # DSPy's own errors are several lines; the first says what is wrong
        raise ProgramError(f"method.program: {path} does not load: {type(exc).__name__}: "
                           f"{str(exc).splitlines()[0] if str(exc) else ''}") from None
    return loaded
