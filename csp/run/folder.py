"""The run folder before and after a run that fails at start: checked writable before Hydra writes into
it, and left as it was found (a new folder removed, a resumed folder's `.hydra` record restored)."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from pydantic import BaseModel, Field

from csp.errors import UsageError

# What Hydra writes into a run folder before the job starts: its config record and the job's log.
HYDRA_DIR = ".hydra"


def folder_of(overrides: list[str], *, multirun: bool) -> Path:
    """The run (or sweep) folder a command line names, up to its first interpolation (`${now:...}`)."""
    key = "hydra.sweep.dir" if multirun else "hydra.run.dir"
    value = next((o.split("=", 1)[1] for o in reversed(overrides) if o.split("=", 1)[0] == key),
                 "multirun" if multirun else "outputs")
    fixed = value.split("${", 1)[0]
    return Path(fixed or ".")


def check_writable(folder: Path, setting: str) -> None:
    """Refuse in one line a folder that cannot be created or written (read-only, a file on the way)."""
    existing = folder
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise UsageError(f"cannot write the run folder {folder}: {existing} is a file, not a folder; "
                         f"choose another with {setting}=DIR")
    try:
        # A real attempt, not os.access: the superuser passes access checks that a read-only mount refuses.
        with tempfile.TemporaryFile(dir=existing):
            pass
    except OSError as exc:
        raise UsageError(f"cannot write the run folder {folder}: {existing} is not writable ({exc.strerror}); "
                         f"choose another with {setting}=DIR") from None


class FolderRecord(BaseModel):
    """What a run folder held before Hydra wrote into it: whether it existed, and its `.hydra` files."""

    path: Path
    existed: bool
    hydra_files: dict[str, bytes] = Field(default_factory=dict)

    @classmethod
    def of(cls, folder: Path) -> FolderRecord:
        folder = folder.absolute()
        hydra = folder / HYDRA_DIR
        files = {p.name: p.read_bytes() for p in sorted(hydra.glob("*")) if p.is_file()} if hydra.is_dir() else {}
        return cls(path=folder, existed=folder.exists(), hydra_files=files)

    def restore(self) -> None:
        """Undo what a run that failed at start wrote: a folder it created goes (with parents it left empty
        below the working folder); a resumed folder gets its own `.hydra` record back."""
        if not self.existed:
            discard(self.path)
            return
        hydra = self.path / HYDRA_DIR
        for name, content in self.hydra_files.items():
            (hydra / name).write_bytes(content)  # the config the folder's results were made with


def discard(folder: Path) -> None:
    """Remove a folder holding only what Hydra wrote at start (nothing of a run), and empty parents below cwd."""
    if not folder.is_dir() or any(p.name != HYDRA_DIR and not p.name.endswith(".log") for p in folder.iterdir()):
        return
    shutil.rmtree(folder)
    cwd = Path.cwd().resolve()
    parent = folder.resolve().parent
    while cwd in parent.parents and not any(parent.iterdir()):
        parent.rmdir()
        parent = parent.parent
